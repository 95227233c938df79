// Scene runners: one fresh GpuContext per run, torn down before its messages are read.
#include "scene.h"

namespace pom::harness {

SceneRun render_scene(const Scene& scene, const ContextOptions& options) {
  SceneRun run;
  GpuContext ctx(options);
  run.output = scene.render(ctx);
  ctx.shutdown();
  run.validation = ctx.validation_log();
  return run;
}

OutputComparison render_native_and_layer(const Scene& scene, const std::string& test_name) {
  ContextOptions native;
  ContextOptions layered;
  layered.through_layer = true;
  const SceneOutput native_output = render_scene(scene, native).output;
  const SceneOutput layer_output = render_scene(scene, layered).output;
  return compare_outputs(native_output, layer_output, test_name);
}

}  // namespace pom::harness
