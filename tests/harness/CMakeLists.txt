# pom_harness: the native-vs-layer image test harness (GoogleTest-agnostic). Scenes link it
# and render the same commands on a native and on a layered Vulkan context.
find_package(PNG REQUIRED)

add_library(pom_harness STATIC
  commands.cpp
  compute.cpp
  gpu_context.cpp
  image_compare.cpp
  pipeline.cpp
  resources.cpp)
target_include_directories(pom_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pom_harness PUBLIC Vulkan::Vulkan PRIVATE PNG::PNG)
