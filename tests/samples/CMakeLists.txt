# pom_sample_tests: the three benchmark-scene samples (samples/) at a small size, natively
# and through the layer in pomegranate mode for n = 1, 4, 16; images compared exactly,
# the layer's statistics checked. Label `samples` (ctest -L samples).
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(pom_sample_tests sample_tests.cpp sample_process.cpp png_compare.cpp)
target_link_libraries(pom_sample_tests PRIVATE PNG::PNG nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(pom_sample_tests PRIVATE
  POM_SAMPLE_MARCH_PATH="$<TARGET_FILE:pom_sample_march>"
  POM_SAMPLE_NURBS_PATH="$<TARGET_FILE:pom_sample_nurbs>"
  POM_SAMPLE_TEX3D_PATH="$<TARGET_FILE:pom_sample_tex3d>")
# The tests run the samples and load the layer from the build tree.
add_dependencies(pom_sample_tests pom_sample_march pom_sample_nurbs pom_sample_tex3d VkLayer_pomegranate)

pom_discover_tests(pom_sample_tests LABELS samples ENVIRONMENT ${POMEGRANATE_TEST_ENV})
