# The paper's three benchmark scenes (section 5, Table 1) as standalone Vulkan programs:
# pom_sample_march, pom_sample_nurbs and pom_sample_tex3d. Each renders headless into an
# offscreen R8G8B8A8_UNORM + D32_SFLOAT target, writes a PNG and prints its triangle and
# fragment counts and frame time; each runs natively or through the Pomegranate layer
# (VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere). See samples/README.md.
find_package(PNG REQUIRED)

add_library(pom_samples_common STATIC
  common/descriptor_set.cpp
  common/fragment_counter.cpp
  common/gpu_buffer.cpp
  common/gpu_image.cpp
  common/graphics_pipeline.cpp
  common/offscreen_target.cpp
  common/png_writer.cpp
  common/sample_options.cpp
  common/sample_runner.cpp
  common/vk_check.cpp
  common/vulkan_context.cpp
  common/window_presenter.cpp)
target_include_directories(pom_samples_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
# Window mode (--window) presents through an xcb window (libxcb1-dev, scripts/install-deps.sh).
find_path(XCB_INCLUDE_DIR xcb/xcb.h REQUIRED)
find_library(XCB_LIBRARY xcb REQUIRED)
target_include_directories(pom_samples_common PRIVATE ${XCB_INCLUDE_DIR})
# --contexts uses VK_POMEGRANATE_parallel_api (include/vulkan/vk_pomegranate_parallel_api.h)
# and one recording thread per context.
find_package(Threads REQUIRED)
target_link_libraries(pom_samples_common PUBLIC Vulkan::Vulkan PNG::PNG pom_parallel_api_header
  PRIVATE ${XCB_LIBRARY} Threads::Threads)

# pom_add_sample(<name> SOURCES <files...> SHADERS <glsl files...>)
function(pom_add_sample name)
  cmake_parse_arguments(ARG "" "" "SOURCES;SHADERS" ${ARGN})
  set(shader_dir "${CMAKE_CURRENT_BINARY_DIR}/${name}_shaders")
  pomegranate_compile_shaders(${name}_shader_headers "${shader_dir}" ${ARG_SHADERS})
  add_executable(${name} ${ARG_SOURCES})
  add_dependencies(${name} ${name}_shader_headers)
  target_include_directories(${name} PRIVATE "${shader_dir}")
  target_link_libraries(${name} PRIVATE pom_samples_common)
endfunction()

pom_add_sample(pom_sample_march
  SOURCES march/march_main.cpp march/marching_cubes.cpp
  SHADERS march/shaders/march.vert march/shaders/march.frag)

pom_add_sample(pom_sample_nurbs
  SOURCES nurbs/nurbs_main.cpp nurbs/nurbs_surface.cpp
  SHADERS nurbs/shaders/nurbs.vert nurbs/shaders/nurbs.frag)

pom_add_sample(pom_sample_tex3d
  SOURCES tex3d/tex3d_main.cpp tex3d/volume_texture.cpp
  SHADERS tex3d/shaders/tex3d.vert tex3d/shaders/tex3d.frag)
