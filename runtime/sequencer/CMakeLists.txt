# The parallel API's software resolution and the sequencer (paper 4.2): plain C++.
add_library(pom_sequencer STATIC parallel_api.cpp sequencer.cpp)
target_include_directories(pom_sequencer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
