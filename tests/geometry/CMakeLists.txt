# Unit and property tests of the CPU geometry stage and the distribution processor
# (runtime/geometry, runtime/distribution, runtime/records). No GPU, no Vulkan.
add_executable(pom_geometry_tests
  test_support.cpp
  assembly_test.cpp
  clipper_test.cpp
  architecture_test.cpp
  distribution_test.cpp
  line_point_test.cpp
  records_test.cpp
  stage_test.cpp
  subdivision_test.cpp
  transform_test.cpp
  triangle_setup_test.cpp
  unfilled_offset_test.cpp
  context_geometry_test.cpp)
target_link_libraries(pom_geometry_tests PRIVATE pom_geometry GTest::gtest_main)
# The reference implementations in the tests must not fuse either.
target_compile_options(pom_geometry_tests PRIVATE -ffp-contract=off)
gtest_discover_tests(pom_geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)

# The ring record and vertex layout headers must stay valid GLSL: compile a kernel that
# includes them.
add_test(NAME geometry/RecordHeadersCompileAsGlsl
  COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${CMAKE_CURRENT_SOURCE_DIR}/../../runtime
          -o ${CMAKE_CURRENT_BINARY_DIR}/records_check.spv
          ${CMAKE_CURRENT_SOURCE_DIR}/records_check.comp)
set_tests_properties(geometry/RecordHeadersCompileAsGlsl PROPERTIES LABELS geometry)
