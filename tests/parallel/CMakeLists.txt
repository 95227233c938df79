# VK_POMEGRANATE_parallel_api through the loader and the layer (docs/parallel-api.md):
# the Figure 4 scene as parallel contexts against its native serial rendering, deadlocks,
# unsupported shapes, enumeration. In capture mode, in pomegranate mode over the paper's
# pipeline counts (the merged pass goes through the same planner and machine as any
# pass, and the contexts outnumber the pipelines), and in passthrough mode (where the
# extension must be absent). In pomegranate mode also random constraint graphs, whose
# executed block order (from the statistics) is checked and rendered natively.
find_package(nlohmann_json 3 REQUIRED)
add_executable(pom_parallel_api_tests parallel_workload.cpp parallel_api_test.cpp random_order_test.cpp
  header_compiles_as_c.c)
target_link_libraries(pom_parallel_api_tests PRIVATE pom_scenes pom_parallel_api_header pom_order_checker
  nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(pom_parallel_api_tests VkLayer_pomegranate)

pom_discover_tests(pom_parallel_api_tests PREFIX "parallel/capture/" LABELS layer parallel
                   ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=capture)
pom_discover_tests(pom_parallel_api_tests PREFIX "parallel/passthrough/" LABELS layer parallel
                   FILTER "ParallelApi.ExtensionIsEnumeratedAndEnabledThroughTheLayerOnly"
                   ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=passthrough)
foreach(n 1 4 16)
  pom_discover_tests(pom_parallel_api_tests PREFIX "parallel/pomegranate-n${n}/" LABELS parallel
                     FILTER "Contexts/Figure4.*:Contexts/Figure4TwoPasses.*:ParallelApi.ContextsWithoutWork:ParallelApi.BarriersWithACountOfOne:Seeds/RandomOrder.*:ParallelInstances.*"
                     ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=pomegranate POMEGRANATE_PIPELINES=${n})
endforeach()
