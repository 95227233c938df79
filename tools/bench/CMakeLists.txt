# Geometry-stage throughput benchmark (not a test): triangles per second through
# assembly + clip + cull + setup + distribution on one core. Measure in a Release or
# RelWithDebInfo build (both -O2).
add_executable(pom_geometry_bench geometry_bench.cpp)
target_link_libraries(pom_geometry_bench PRIVATE pom_geometry)
target_compile_options(pom_geometry_bench PRIVATE -O2)
