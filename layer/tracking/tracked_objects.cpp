// Small queries on the tracked states of tracked_objects.h.
#include "tracking/tracked_objects.h"

#include <algorithm>

namespace pom {

bool GraphicsPipelineState::is_dynamic(VkDynamicState state) const {
  return std::find(dynamic_states.begin(), dynamic_states.end(), state) != dynamic_states.end();
}

const ShaderStageState* GraphicsPipelineState::stage(VkShaderStageFlagBits which) const {
  for (const ShaderStageState& s : stages)
    if (s.stage == which) return &s;
  return nullptr;
}

}  // namespace pom
