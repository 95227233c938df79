// ReplayContext implementation (see replay.h).
#include "capture/replay.h"

#include "capture/command_recorder.h"
#include "common/log.h"
#include "layer_state.h"

namespace pom {

namespace {
// Secondaries cannot legally nest (no VK_EXT_nested_command_buffer here); the bound only
// protects against a command buffer that executes itself.
constexpr int kMaxReplayDepth = 8;
}  // namespace

const CommandDispatch& ReplayContext::dispatch() const { return device_.dispatch.commands; }

void ReplayContext::replay_list(const CommandRecorder& list) {
  if (depth_ >= kMaxReplayDepth) {
    POM_LOG_ERROR("secondary command buffers nested deeper than %d; the rest is not replayed", kMaxReplayDepth);
    fail(VK_ERROR_UNKNOWN);
    return;
  }
  ++depth_;
  for (const CommandHeader* cmd = list.first(); cmd; cmd = cmd->next) replay_command(*cmd, *this);
  --depth_;
}

}  // namespace pom
