// The first half of planning a render pass: from its begin command (and the render
// pass, framebuffer, views and images the layer tracks) to the render area, the
// framebuffer extent and the attachments, or the reason this version cannot render it.
#pragma once

#include <string>

#include "expansion/render_pass_plan.h"

namespace pom {

struct ObjectTracker;

// Fills the attachment part of `plan` (begin_command must be set: CmdBeginRenderPass,
// CmdBeginRenderPass2 or CmdBeginRendering). Returns "" or the unsupported reason.
std::string plan_attachments(const ObjectTracker& objects, RenderPassPlan& plan);

}  // namespace pom
