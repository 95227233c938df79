# The network's rings: CPU layout and operations, and the kernels' ring_access.glsl.
pomegranate_compile_shaders(pom_ring_test_shaders "${CMAKE_CURRENT_BINARY_DIR}/shaders" ring_pump.comp)
add_executable(pom_ring_tests ring_test.cpp)
add_dependencies(pom_ring_tests pom_ring_test_shaders)
target_include_directories(pom_ring_tests PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_ring_tests PRIVATE pom_rings pom_harness GTest::gtest_main)
pom_discover_tests(pom_ring_tests LABELS unit ENVIRONMENT ${POMEGRANATE_TEST_ENV})
