# The rasterizer kernel (compute_shaders/rasterizer.comp): CPU geometry stage -> primitive
# rings -> kernel pumped in rounds, checked against brute-force edge functions and native
# lavapipe coverage.
pomegranate_compile_shaders(pom_raster_test_shaders "${CMAKE_CURRENT_BINARY_DIR}/shaders"
  ${CMAKE_SOURCE_DIR}/compute_shaders/rasterizer.comp
  quad_sink.comp
  clip_position.vert
  count_coverage.frag)
add_executable(pom_raster_tests raster_test.cpp)
add_dependencies(pom_raster_tests pom_raster_test_shaders)
target_include_directories(pom_raster_tests PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_raster_tests PRIVATE pom_geometry pom_rings pom_harness GTest::gtest_main)
# The test builds clip-space vertices whose window positions it relies on: no contraction.
target_compile_options(pom_raster_tests PRIVATE -ffp-contract=off)
pom_discover_tests(pom_raster_tests LABELS raster ENVIRONMENT ${POMEGRANATE_TEST_ENV})
