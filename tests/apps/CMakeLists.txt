# placeholder during development
find_package(PNG REQUIRED)
add_subdirectory(frame_dump_layer)
add_executable(pom_image_compare image_compare/pom_image_compare.cpp)
target_link_libraries(pom_image_compare PRIVATE PNG::PNG)
