# The fragment side of the pipeline: CPU geometry stage -> primitive rings -> rasterizer ->
# texture stage -> fragment processors pumped in rounds, colour and depth compared with
# native lavapipe drawing the same triangles. pom_fragment_tests runs the kernels with
# quad_router.comp (a flat-colour texture stand-in) and its own pump; pom_texture_stage_tests
# runs runtime/machine's FragmentMachine with the app's translated fragment shader.
pomegranate_compile_shaders(pom_fragment_test_shaders "${CMAKE_CURRENT_BINARY_DIR}/shaders"
  ${CMAKE_SOURCE_DIR}/compute_shaders/rasterizer.comp
  ${CMAKE_SOURCE_DIR}/compute_shaders/quad_router.comp
  ${CMAKE_SOURCE_DIR}/compute_shaders/fragment_processor.comp
  ${CMAKE_SOURCE_DIR}/compute_shaders/display.comp
  flat_color.vert
  flat_color.frag
  varying_color.vert
  smooth_color.frag
  flat_varying.frag
  discard_color.frag
  frag_coord.frag
  tinted_color.frag
  mrt_color.frag
  uint_color.frag)
# The test builds clip-space vertices whose window positions it relies on: no contraction.
add_library(pom_fragment_scenes STATIC random_triangles.cpp)
target_compile_options(pom_fragment_scenes PRIVATE -ffp-contract=off)

add_executable(pom_fragment_tests fragment_test.cpp)
add_dependencies(pom_fragment_tests pom_fragment_test_shaders)
target_include_directories(pom_fragment_tests PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_fragment_tests PRIVATE pom_fragment_scenes pom_machine pom_geometry pom_rings pom_harness
                      GTest::gtest_main)
target_compile_options(pom_fragment_tests PRIVATE -ffp-contract=off)
pom_discover_tests(pom_fragment_tests LABELS fragment ENVIRONMENT ${POMEGRANATE_TEST_ENV})

# The fragment machine (runtime/machine) with the real texture stage: the app's fragment
# shader translated by pom_shader, compared with native lavapipe.
add_executable(pom_texture_stage_tests texture_stage_test.cpp texture_stage_scene.cpp fragment_ops_test.cpp)
add_dependencies(pom_texture_stage_tests pom_fragment_test_shaders)
target_include_directories(pom_texture_stage_tests PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_texture_stage_tests PRIVATE pom_fragment_scenes pom_machine pom_shader pom_harness
                      GTest::gtest_main)
target_compile_options(pom_texture_stage_tests PRIVATE -ffp-contract=off)
pom_discover_tests(pom_texture_stage_tests LABELS fragment ENVIRONMENT ${POMEGRANATE_TEST_ENV})
