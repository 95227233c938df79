# The Pomegranate machine: plain C++ that can be unit-tested without a GPU.
add_library(pom_runtime STATIC
  common/log.cpp
  common/settings.cpp)
target_include_directories(pom_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_runtime PUBLIC Threads::Threads)

add_subdirectory(sequencer)
