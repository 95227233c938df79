# pom_scene_tests: the conformance scenes, each rendered natively and through the layer in
# the same process (Scenes/Capture.Identical/<scene>) and under the validation layer
# (Scenes/Validation.NoErrors/<scene>). Shaders are compiled to headers at build time.
pomegranate_compile_shaders(pom_scene_shaders "${CMAKE_CURRENT_BINARY_DIR}/shaders"
  shaders/centroid_color.frag
  shaders/cube_map.frag
  shaders/facing_color.frag
  shaders/flat_color.frag
  shaders/discard.frag
  shaders/draw_id_color.vert
  shaders/dual_source.frag
  shaders/early_discard.frag
  shaders/early_tests.frag
  shaders/explicit_lod_texture.frag
  shaders/front_facing.frag
  shaders/homogeneous_color.vert
  shaders/instanced.vert
  shaders/location1_only.frag
  shaders/mrt.frag
  shaders/no_output.frag
  shaders/point_sprite.frag
  shaders/point_sprite.vert
  shaders/points.vert
  shaders/pos_color.vert
  shaders/push_constants.frag
  shaders/push_constants.vert
  shaders/sample_mask.frag
  shaders/textured.frag
  shaders/textured.vert
  shaders/tinted_texture.frag
  shaders/uint_only.frag
  shaders/uint_output.frag
  shaders/vertex_color.frag
  shaders/viewport_index.vert
  shaders/wide_range_outputs.frag)

# The scenes themselves, shared by the tests and the render benchmark.
add_library(pom_scenes STATIC
  scene_common.cpp
  scene_list.cpp
  scenes_blend_ops.cpp
  scenes_blending.cpp
  scenes_commands.cpp
  scenes_depth_stencil.cpp
  scenes_depth_stencil_ops.cpp
  scenes_dynamic.cpp
  scenes_dynamic_state3.cpp
  scenes_formats.cpp
  scenes_geometry.cpp
  scenes_passes.cpp
  scenes_rasterization.cpp
  scenes_rasterization_state.cpp
  scenes_queries.cpp
  scenes_segments.cpp
  scenes_shader_outputs.cpp
  scenes_textures.cpp)
add_dependencies(pom_scenes pom_scene_shaders)
target_include_directories(pom_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_scenes PUBLIC pom_harness)

add_executable(pom_scene_tests
  harness_self_test.cpp
  layer_statistics.cpp
  scene_tests.cpp
  visualisation_tests.cpp
  statistics_tests.cpp)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(pom_scene_tests PRIVATE pom_scenes pom_machine nlohmann_json::nlohmann_json GTest::gtest_main)
# The layered runs load the layer from the build tree: build it (and its manifest) first.
add_dependencies(pom_scene_tests VkLayer_pomegranate)

# Test names stay Scenes/Capture.Identical/<scene> (NO_PRETTY_VALUES inside). In capture
# mode every command buffer is recorded and replayed to the driver.
pom_discover_tests(pom_scene_tests LABELS scenes ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=capture)
# The same scenes in the layer's default mode, pomegranate (POMEGRANATE_MODE unset, n = 4):
# render passes on the machine, the COMPUTE stage added to every layout and push-constant
# call of the application; images must stay identical, each scene asserts from the
# statistics which path it took, and the validation layer below must stay silent.
pom_discover_tests(pom_scene_tests PREFIX "pomegranate-mode/" LABELS scenes ENVIRONMENT ${POMEGRANATE_TEST_ENV})
# Pomegranate mode over the pipeline counts of the paper's experiments (4 above), and with
# every FIFO at one entry per ring: ordering and back-pressure under stress must not
# change a pixel.
foreach(n 1 2 16 64)
  pom_discover_tests(pom_scene_tests PREFIX "pomegranate-n${n}/" FILTER "Scenes/Capture.*" LABELS scenes
                     ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=pomegranate POMEGRANATE_PIPELINES=${n})
endforeach()
# The paper's comparison architectures (section 5.4, docs/statistics.md): they distribute
# the work differently and must render the same pixels. Only the distribution policy
# differs from Pomegranate's, so they run the scenes whose pixels depend on how primitives
# are split and ordered over the rasterizers (order-dependent blending, subdivided and
# tiny primitives, clipping, lines and points, many draws and state changes, textures,
# stencil and depth ops), not every scene: that keeps the suite within its CI budget.
set(architecture_scenes triangles alpha_blending blend_ops giant_triangles tiny_triangles clip_planes lines
    points many_pipelines multiple_render_targets mipmapped_texture stencil_ops depth_compare_ops
    indexed_strip_restart dynamic_rendering discard)
list(TRANSFORM architecture_scenes PREPEND "Scenes/Capture.Identical/" OUTPUT_VARIABLE architecture_filter)
list(JOIN architecture_filter ":" architecture_filter)
foreach(arch sort-first sort-middle-tiled sort-middle-interleaved sort-last)
  pom_discover_tests(pom_scene_tests PREFIX "pomegranate-arch-${arch}/" FILTER "${architecture_filter}" LABELS scenes
                     ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=pomegranate POMEGRANATE_ARCH=${arch})
endforeach()
pom_discover_tests(pom_scene_tests PREFIX "pomegranate-min-fifo/" FILTER "Scenes/Capture.*" LABELS scenes
                   ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=pomegranate POMEGRANATE_FIFO_PRIMITIVE=1
                               POMEGRANATE_FIFO_TEXTURE=1 POMEGRANATE_FIFO_FRAGMENT=1)

# The render benchmark (tools/bench/render_bench.cpp; not a test): every scene natively and
# through the layer in one run, median scene times and the layer / native ratio for
# several pipeline counts. Built here because it reuses the harness and the scenes.
add_executable(pom_render_bench ${CMAKE_SOURCE_DIR}/tools/bench/render_bench.cpp layer_statistics.cpp)
target_link_libraries(pom_render_bench PRIVATE pom_scenes nlohmann_json::nlohmann_json)
add_dependencies(pom_render_bench VkLayer_pomegranate)
