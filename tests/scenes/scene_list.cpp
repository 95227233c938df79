// The list of every scene, by topic file (scene_common.h), for the tests and the
// render benchmark.
#include "scene_common.h"

namespace pom::scenes {

const std::vector<harness::Scene>& all_scenes() {
  static const std::vector<harness::Scene> scenes = [] {
    std::vector<harness::Scene> list;
    for (auto group : {geometry_scenes, depth_stencil_scenes, blending_scenes, texture_scenes, command_scenes,
                       dynamic_scenes, segment_scenes, blend_op_scenes, depth_stencil_op_scenes, format_scenes,
                       rasterization_scenes, pass_scenes, rasterization_state_scenes, shader_output_scenes,
                       query_scenes, dynamic_state3_scenes}) {
      std::vector<harness::Scene> more = group();
      list.insert(list.end(), more.begin(), more.end());
    }
    return list;
  }();
  return scenes;
}

const harness::Scene& scene_named(const std::string& name) {
  for (const harness::Scene& scene : all_scenes())
    if (scene.name == name) return scene;
  throw harness::HarnessError("no scene named " + name);
}

}  // namespace pom::scenes
