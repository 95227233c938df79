# The fragment side of the pipeline (compute_shaders/quad_router.comp,
# fragment_processor.comp, display.comp): CPU geometry stage -> primitive rings ->
# rasterizer -> router -> fragment processors pumped in rounds, colour and depth compared
# with native lavapipe drawing the same triangles.
pomegranate_compile_shaders(pom_fragment_test_shaders "${CMAKE_CURRENT_BINARY_DIR}/shaders"
  ${CMAKE_SOURCE_DIR}/compute_shaders/rasterizer.comp
  ${CMAKE_SOURCE_DIR}/compute_shaders/quad_router.comp
  ${CMAKE_SOURCE_DIR}/compute_shaders/fragment_processor.comp
  ${CMAKE_SOURCE_DIR}/compute_shaders/display.comp
  flat_color.vert
  flat_color.frag)
add_executable(pom_fragment_tests fragment_test.cpp)
add_dependencies(pom_fragment_tests pom_fragment_test_shaders)
target_include_directories(pom_fragment_tests PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_fragment_tests PRIVATE pom_geometry pom_rings pom_harness GTest::gtest_main)
# The test builds clip-space vertices whose window positions it relies on: no contraction.
target_compile_options(pom_fragment_tests PRIVATE -ffp-contract=off)
pom_discover_tests(pom_fragment_tests LABELS fragment ENVIRONMENT ${POMEGRANATE_TEST_ENV})
