# Unit tests of plain C++ parts: settings, and the layer's capture machinery.
add_executable(pom_unit_tests
  settings_test.cpp
  command_arena_test.cpp)
target_link_libraries(pom_unit_tests PRIVATE pom_runtime pom_layer_core GTest::gtest_main)
pom_discover_tests(pom_unit_tests LABELS unit)
