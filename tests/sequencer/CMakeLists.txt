# The parallel API resolution and the sequencer, against independent checkers: the
# schedule checker (resolved items) and the block-order checker (the program and the
# order of blocks alone; also used by the image tests of tests/parallel).
add_library(pom_order_checker STATIC order_checker.cpp random_program.cpp)
target_include_directories(pom_order_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_order_checker PUBLIC pom_sequencer)

add_executable(pom_sequencer_tests sequencer_test.cpp schedule_checker.cpp random_graphs_test.cpp)
target_link_libraries(pom_sequencer_tests PRIVATE pom_sequencer pom_order_checker GTest::gtest_main)
pom_discover_tests(pom_sequencer_tests LABELS unit)
