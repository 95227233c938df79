# libVkLayer_pomegranate.so: the layer. Thin: loader interface, dispatch, capture of
# commands (generated from vk.xml) and replay at submit; the machine lives in runtime/.
set(VK_REGISTRY "/usr/share/vulkan/registry/vk.xml" CACHE FILEPATH "Vulkan registry the capture code is generated from")
set(GEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")
add_custom_command(
  OUTPUT "${GEN_DIR}/commands.gen.h" "${GEN_DIR}/commands.gen.cpp"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${GEN_DIR}"
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/codegen/gen_commands.py"
          --registry "${VK_REGISTRY}" --header "${GEN_DIR}/commands.gen.h"
          --source "${GEN_DIR}/commands.gen.cpp" --report "${GEN_DIR}/capture-report.txt"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/codegen/gen_commands.py" "${VK_REGISTRY}"
  COMMENT "Generating command capture from vk.xml"
  VERBATIM)

# Everything but the exported entry points, as a static library so that unit tests can
# exercise capture, the arena and the registries without going through the loader.
add_library(pom_layer_core STATIC
  layer_state.cpp
  proc_addr.cpp
  instance.cpp
  device.cpp
  command_buffers.cpp
  queue_submit.cpp
  compute_stage_layouts.cpp
  tracking/tracked_objects.cpp
  tracking/pipeline_copy.cpp
  tracking/render_pass_copy.cpp
  tracking/pipeline_objects.cpp
  tracking/usage_patches.cpp
  tracking/resource_objects.cpp
  expansion/render_pass_plan.cpp
  expansion/plan_attachments.cpp
  expansion/pipeline_support.cpp
  expansion/graphics_state.cpp
  expansion/dynamic_state.cpp
  expansion/compute_stage.cpp
  expansion/vertex_shading.cpp
  expansion/pomegranate_device.cpp
  expansion/render_pass_executor.cpp
  expansion/pass_attachments.cpp
  expansion/pass_draw_loop.cpp
  expansion/query_results.cpp
  expansion/parallel_draws.cpp
  expansion/draw_translation.cpp
  expansion/submit_expansion.cpp
  dispatch/dispatch_tables.cpp
  capture/command_arena.cpp
  capture/command_kinds.cpp
  capture/replay.cpp
  capture/special_commands.cpp
  capture/submit_tracker.cpp
  parallel/parallel_api_objects.cpp
  parallel/parallel_program.cpp
  parallel/merged_pass.cpp
  parallel/parallel_submit.cpp
  "${GEN_DIR}/commands.gen.cpp")
target_include_directories(pom_layer_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${GEN_DIR}")
target_compile_definitions(pom_layer_core PUBLIC VK_NO_PROTOTYPES)
# The occlusion-query writer's shaders (compute_shaders/query_samples.*).
target_include_directories(pom_layer_core PRIVATE "${CMAKE_BINARY_DIR}/compute_shaders/kernels")
add_dependencies(pom_layer_core pom_stage_kernels)
target_link_libraries(pom_layer_core PUBLIC pom_runtime pom_machine pom_shader pom_geometry pom_gpu pom_sequencer
  pom_parallel_api_header Vulkan::Headers Threads::Threads)
set_target_properties(pom_layer_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(VkLayer_pomegranate MODULE layer_main.cpp)
target_link_libraries(VkLayer_pomegranate PRIVATE pom_layer_core ${CMAKE_DL_LIBS})
set_target_properties(VkLayer_pomegranate PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
target_link_options(VkLayer_pomegranate PRIVATE
  "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map" "-Wl,--no-undefined")

include(GNUInstallDirs)
install(TARGETS VkLayer_pomegranate LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
