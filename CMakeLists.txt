# Pomegranate-VK: a Vulkan layer that runs an application's draws on a software model of
# the Pomegranate sort-everywhere architecture (Eldridge, Igehy, Hanrahan, SIGGRAPH 2000).
cmake_minimum_required(VERSION 3.25)
project(PomegranateVK VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(POMEGRANATE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(POMEGRANATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POMEGRANATE_BUILD_TESTS "Build the unit tests, image harness and application tests" ON)

add_compile_options(-Wall -Wextra -Wshadow -Wno-missing-field-initializers)
if(POMEGRANATE_WERROR)
  add_compile_options(-Werror)
endif()
if(POMEGRANATE_SANITIZE)
  # No vptr checks: Debian's glslang is built without RTTI, so its classes have no
  # typeinfo for UBSan to compare against.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan 1.3 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/CompileShaders.cmake)

# include/vulkan/vk_pomegranate_parallel_api.h: the header of the layer's own device
# extension, for applications (installed beside the Vulkan headers) and for the layer,
# the samples and the tests (the pom_parallel_api_header target).
add_library(pom_parallel_api_header INTERFACE)
target_include_directories(pom_parallel_api_header INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(pom_parallel_api_header INTERFACE Vulkan::Headers)
include(GNUInstallDirs)
install(FILES include/vulkan/vk_pomegranate_parallel_api.h DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vulkan")

add_subdirectory(runtime)
add_subdirectory(compute_shaders)
add_subdirectory(layer)
add_subdirectory(icd_json)
add_subdirectory(samples)
add_subdirectory(tools)

if(POMEGRANATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
