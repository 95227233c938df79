# Tests: unit tests of the runtime, the native-vs-layer image harness and its scenes, and
# real applications (vkcube, gfxreconstruct traces) under Xvfb.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test that loads the layer finds the manifest in the build tree, and runs on
# lavapipe only, so results do not depend on which other ICDs a machine has.
set(POMEGRANATE_TEST_ENV
  "VK_ADD_LAYER_PATH=${CMAKE_BINARY_DIR}/icd_json"
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "POMEGRANATE_TEST_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts")

add_subdirectory(unit)
add_subdirectory(layer)
add_subdirectory(harness)
add_subdirectory(scenes)
add_subdirectory(apps)
