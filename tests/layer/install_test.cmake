# Installs the build into PREFIX, then runs the loader tests with only the installed
# manifest on the layer path (cmake -P script; see tests/layer/CMakeLists.txt).
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" --component Unspecified
                RESULT_VARIABLE result OUTPUT_QUIET)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${result})")
endif()
file(GLOB manifest "${PREFIX}/share/vulkan/explicit_layer.d/VkLayer_pomegranate.json")
if(NOT manifest)
  message(FATAL_ERROR "no manifest installed in ${PREFIX}/share/vulkan/explicit_layer.d")
endif()
set(ENV{VK_ADD_LAYER_PATH} "${PREFIX}/share/vulkan/explicit_layer.d")
execute_process(COMMAND "${TEST_BINARY}" --gtest_filter=LayerLoader.*:Replay.TransferCommandsWithDeepCopiedData
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the layer tests failed with the installed layer (${result})")
endif()
