// The Scene interface and the runners: a scene records and submits all of its own commands
// on whatever GpuContext it is given and returns the read-back images, so the native and the
// layered run see exactly the same command stream. The runners create a fresh context per
// run, in this process, and compare or collect validation messages.
#pragma once

#include "gpu_context.h"
#include "image_compare.h"
#include "image_data.h"

#include <functional>
#include <string>
#include <vector>

namespace pom::harness {

struct Scene {
  std::string name;    // used as the gtest parameter name: letters, digits and '_' only
  std::string covers;  // one line: which Vulkan features the scene exercises
  std::function<SceneOutput(GpuContext&)> render;
};

struct SceneRun {
  SceneOutput output;
  ValidationLog validation;  // collected after the context was fully torn down
};

// Renders `scene` once on a fresh context with `options`, tears the context down (so leak
// reports are included) and returns the images and the validation messages.
inline SceneRun render_scene(const Scene& scene, const ContextOptions& options) {
  SceneRun run;
  GpuContext ctx(options);
  run.output = scene.render(ctx);
  ctx.shutdown();
  run.validation = ctx.validation_log();
  return run;
}

// Renders natively, then through the layer (no validation), one after the other in this
// process, and compares; artifacts go to artifact_directory_for(test_name). With
// POM_HARNESS_SECOND_RUN_NATIVE=1 the second run is native as well (see GpuContext), which
// checks that a scene is deterministic on its own.
inline OutputComparison render_native_and_layer(const Scene& scene, const std::string& test_name) {
  ContextOptions native;
  ContextOptions layered;
  layered.through_layer = true;
  const SceneOutput native_output = render_scene(scene, native).output;
  const SceneOutput layer_output = render_scene(scene, layered).output;
  return compare_outputs(native_output, layer_output, test_name);
}

}  // namespace pom::harness
