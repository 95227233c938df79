add_executable(pom_unit_tests
  settings_test.cpp)
target_link_libraries(pom_unit_tests PRIVATE pom_runtime GTest::gtest_main)
gtest_discover_tests(pom_unit_tests DISCOVERY_TIMEOUT 60)
