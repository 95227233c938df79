# The Pomegranate machine: plain C++ that can be unit-tested without a GPU.
add_library(pom_runtime STATIC
  common/log.cpp
  common/settings.cpp
  stats/render_statistics.cpp)
target_include_directories(pom_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_runtime PUBLIC Threads::Threads)

add_subdirectory(sequencer)

# The CPU geometry stage and the distribution processor (issue 4): plain C++, no Vulkan.
# Floating-point contraction is off so that only the explicit std::fma calls fuse, as in
# lavapipe (LAVAPIPE-EXACTNESS.md).
add_library(pom_geometry STATIC
  geometry/clipper.cpp
  geometry/draw_region.cpp
  geometry/geometry_stage.cpp
  geometry/line_setup.cpp
  geometry/point_setup.cpp
  geometry/primitive_assembly.cpp
  geometry/triangle_setup.cpp
  geometry/unfilled_offset.cpp
  geometry/vertex_transform.cpp
  distribution/distributor.cpp
  geometry/context_geometry.cpp)
target_include_directories(pom_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pom_geometry PRIVATE -ffp-contract=off -fno-fast-math)
target_link_libraries(pom_geometry PUBLIC Threads::Threads)  # the contexts' geometry units

# pom_shader: the shader translator (app vertex/fragment SPIR-V -> compute), usable and
# tested on its own (docs/shader-translation.md).
find_package(SPIRV-Tools-opt REQUIRED)
find_package(SPIRV-Tools-link REQUIRED)
find_package(glslang REQUIRED)
add_library(pom_shader STATIC
  shader/spirv_module.cpp
  shader/interface_rewriter.cpp
  shader/fragment_rewriter.cpp
  shader/fragment_control_flow.cpp
  shader/fragment_input_attachments.cpp
  shader/vertex_formats.cpp
  shader/vertex_wrapper.cpp
  shader/fragment_wrapper.cpp
  shader/wrapper_linkage.cpp
  shader/spirv_tools.cpp
  shader/translator.cpp)
target_include_directories(pom_shader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_shader PUBLIC Vulkan::Headers
  PRIVATE SPIRV-Tools-link SPIRV-Tools-opt SPIRV-Tools-static glslang::glslang glslang::SPIRV
          glslang::glslang-default-resource-limits)

# Ring buffers of the network (layout shared with the kernels in records/ring_layout.h).
add_library(pom_rings STATIC rings/ring_network.cpp)
target_include_directories(pom_rings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The runtime's Vulkan plumbing for its GPU stages (device-function table, host buffers,
# storage-buffer kernels, a command runner); used by the layer and by tests alike.
add_library(pom_gpu STATIC vulkan/device_functions.cpp vulkan/device_context.cpp vulkan/kernel_timer.cpp)
target_include_directories(pom_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_gpu PUBLIC Vulkan::Headers)

# The fragment side of the machine (runtime/machine): rings, texture stage around the
# app's translated fragment shader, fragment processors and display, pumped in rounds.
# Uses pom_shader's headers only (FragmentOutputLayout) and the stage kernels' headers.
add_library(pom_machine STATIC machine/pass_work.cpp machine/fragment_machine.cpp machine/fragment_pump.cpp
            machine/fragment_state.cpp machine/host_rsqrt.cpp)
target_include_directories(pom_machine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_BINARY_DIR}/compute_shaders/kernels)
target_link_libraries(pom_machine PUBLIC pom_gpu pom_geometry pom_rings pom_runtime Vulkan::Headers)
add_dependencies(pom_machine pom_stage_kernels)
# The depth offset is added to the z plane in fp32, as quad_router.comp does: no contraction.
target_compile_options(pom_machine PRIVATE -ffp-contract=off -fno-fast-math)
