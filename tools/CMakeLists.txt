# Developer tools that are not tests: benchmarks.
add_subdirectory(bench)

# The report generator's unit test (tools/report: Python standard library only). This
# directory is added before the top level enables testing, so it enables it itself.
if(POMEGRANATE_BUILD_TESTS)
  # scripts/install-deps.sh installs python3; without it the test cannot run, so say so.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  enable_testing()
  add_test(NAME report_generator COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report.py)
  set_tests_properties(report_generator PROPERTIES LABELS unit)
endif()
