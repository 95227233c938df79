// Kinds of captured commands that several parts of the layer tell apart: render pass
// begins and ends, draws, and state commands (whose effect is command-buffer state, so
// that replaying them again re-creates the state a later command expects).
#pragma once

#include "commands.gen.h"

namespace pom {

// vkCmdBeginRenderPass, vkCmdBeginRenderPass2, vkCmdBeginRendering (KHR aliases are
// captured as the core commands).
bool is_render_pass_begin(CmdType type);
// The end command that matches a begin of type `begin`.
bool ends_render_pass_begun_by(CmdType begin, CmdType type);
// Every vkCmdDraw* command.
bool is_draw_command(CmdType type);
// Bindings, push constants, push descriptors and dynamic state (vkCmdSet* except events).
bool is_state_command(CmdType type);

}  // namespace pom
