# pom_image_compare: BMP/PNG to alpha-free PNG, exact comparison with a diff image; used by
# the application tests and by `pomegranate compare` (installed to libexec/pomegranate).
find_package(PNG REQUIRED)
add_executable(pom_image_compare pom_image_compare.cpp)
target_link_libraries(pom_image_compare PRIVATE PNG::PNG)
install(TARGETS pom_image_compare RUNTIME DESTINATION "${CMAKE_INSTALL_LIBEXECDIR}/pomegranate")
