# The parallel API resolution and the sequencer, against an independent schedule checker.
add_executable(pom_sequencer_tests sequencer_test.cpp schedule_checker.cpp)
target_link_libraries(pom_sequencer_tests PRIVATE pom_sequencer GTest::gtest_main)
pom_discover_tests(pom_sequencer_tests LABELS unit)
