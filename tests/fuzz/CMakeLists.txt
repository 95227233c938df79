# The random-scene fuzzer (issue 16): pom_fuzz for any range of seeds (scripts/fuzz.sh),
# and a fixed budget of seeds per pipeline count in the suite.
pomegranate_compile_shaders(pom_fuzz_shaders "${CMAKE_CURRENT_BINARY_DIR}/shaders"
  shaders/fuzz_flat.frag
  shaders/fuzz_noperspective.frag
  shaders/fuzz_overflow.frag
  shaders/fuzz_point.vert)

find_package(nlohmann_json 3 REQUIRED)
add_library(pom_fuzz_scenes STATIC fuzz_scene.cpp fuzz_run.cpp ${CMAKE_SOURCE_DIR}/tests/scenes/layer_statistics.cpp)
add_dependencies(pom_fuzz_scenes pom_fuzz_shaders)
target_include_directories(pom_fuzz_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_fuzz_scenes PUBLIC pom_scenes nlohmann_json::nlohmann_json)

add_executable(pom_fuzz fuzz_main.cpp)
target_link_libraries(pom_fuzz PRIVATE pom_fuzz_scenes)
add_dependencies(pom_fuzz VkLayer_pomegranate)

add_executable(pom_fuzz_tests fuzz_test.cpp)
target_link_libraries(pom_fuzz_tests PRIVATE pom_fuzz_scenes GTest::gtest_main)
add_dependencies(pom_fuzz_tests VkLayer_pomegranate)

# The CI budget: seeds 1..60 at n = 1, 4 and 64 in pomegranate mode (about 80 s in all).
foreach(n 1 4 64)
  add_test(NAME fuzz/n${n}/Fuzz.RandomScenesMatchNative COMMAND pom_fuzz_tests --gtest_filter=Fuzz.RandomScenesMatchNative)
  set_tests_properties(fuzz/n${n}/Fuzz.RandomScenesMatchNative PROPERTIES
    ENVIRONMENT "${POMEGRANATE_TEST_ENV};POMEGRANATE_MODE=pomegranate;POMEGRANATE_PIPELINES=${n};POM_FUZZ_SEEDS=1..60"
    LABELS fuzz)
endforeach()

# Scenes the fuzzer found, kept as regressions (fuzz_test.cpp, FuzzRegressions).
add_test(NAME fuzz/FuzzRegressions COMMAND pom_fuzz_tests --gtest_filter=FuzzRegressions.*)
set_tests_properties(fuzz/FuzzRegressions PROPERTIES
  ENVIRONMENT "${POMEGRANATE_TEST_ENV};POMEGRANATE_MODE=pomegranate;POMEGRANATE_PIPELINES=4" LABELS fuzz)
