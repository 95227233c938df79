# Developer tools that are not tests: benchmarks.
add_subdirectory(bench)
