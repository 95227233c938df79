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
SceneRun render_scene(const Scene& scene, const ContextOptions& options);

// Renders natively, then through the layer (no validation), and compares; artifacts go to
// artifact_directory_for(test_name). Set POM_HARNESS_SECOND_RUN_NATIVE=1 to make the second
// run native as well (to check that a scene is deterministic on its own).
OutputComparison render_native_and_layer(const Scene& scene, const std::string& test_name);

}  // namespace pom::harness
