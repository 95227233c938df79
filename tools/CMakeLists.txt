# Tools: benchmarks (programs that print figures), the frame-dump layer and the image
# comparer (used by the application tests and the `pomegranate` command), and the
# `pomegranate` command itself with the report generator it calls.
add_subdirectory(bench)
add_subdirectory(frame_dump)
add_subdirectory(image_compare)
add_subdirectory(pomegranate)

# The report generator's unit test (tools/report: Python standard library only). This
# directory is added before the top level enables testing, so it enables it itself.
if(POMEGRANATE_BUILD_TESTS)
  # scripts/install-deps.sh installs python3; without it the test cannot run, so say so.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  enable_testing()
  add_test(NAME report_generator COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report.py)
  set_tests_properties(report_generator PROPERTIES LABELS unit)
endif()
