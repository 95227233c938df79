# Unit tests of plain C++ parts: settings, the layer's capture machinery, and the kernels'
# float divisions (records/small_division.h).
add_executable(pom_unit_tests
  settings_test.cpp
  command_arena_test.cpp
  small_division_test.cpp)
target_link_libraries(pom_unit_tests PRIVATE pom_runtime pom_layer_core GTest::gtest_main)
pom_discover_tests(pom_unit_tests LABELS unit)
