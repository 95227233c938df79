# Tests: unit tests of the runtime, the native-vs-layer image harness and its scenes, and
# real applications (vkcube, gfxreconstruct traces) under Xvfb.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test that loads the layer finds the manifest in the build tree, and runs on
# lavapipe only, so results do not depend on which other ICDs a machine has.
set(POMEGRANATE_TEST_ENV
  "VK_ADD_LAYER_PATH=${CMAKE_BINARY_DIR}/icd_json"
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "POMEGRANATE_TEST_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts")

# In a sanitizer build the layer is ASan-instrumented; programs that are not (vulkaninfo,
# vkcube, gfxrecon-replay) must preload ASan's runtime, which insists on coming first.
set(POMEGRANATE_ASAN_RUNTIME "")
if(POMEGRANATE_SANITIZE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(IS_ABSOLUTE "${asan_runtime}" AND EXISTS "${asan_runtime}")
    set(POMEGRANATE_ASAN_RUNTIME "${asan_runtime}")
  else()
    message(WARNING "ASan runtime not found (${CMAKE_CXX_COMPILER} -print-file-name=libasan.so); "
                    "tests of uninstrumented programs will fail to load the instrumented layer")
  endif()
endif()

# pom_discover_tests(<target> [PREFIX <prefix>] [LABELS <label>...] [ENVIRONMENT <VAR=value>...])
# gtest_discover_tests() with an environment that arrives whole. On CMake 3.25 its
# PROPERTIES ENVIRONMENT re-splits a list (escaping does not survive), so only the first
# variable would reach the tests; instead a CTest include file, run after the discovered
# tests are added, sets the properties on each of them.
function(pom_discover_tests target)
  cmake_parse_arguments(ARG "" "PREFIX;FILTER" "LABELS;ENVIRONMENT" ${ARGN})
  string(MAKE_C_IDENTIFIER "${target}_${ARG_PREFIX}" id)
  set(filter)
  if(ARG_FILTER)
    set(filter TEST_FILTER "${ARG_FILTER}")
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${ARG_PREFIX}" DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
                       TEST_LIST ${id}_TESTS ${filter})
  set(POM_ENVIRONMENT "${ARG_ENVIRONMENT}")
  set(POM_LABELS "${ARG_LABELS}")
  set(POM_LIST "${id}_TESTS")
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${id}_properties.cmake")
  file(CONFIGURE OUTPUT "${script}" CONTENT [=[
if(@POM_LIST@)
  set_tests_properties(${@POM_LIST@} PROPERTIES ENVIRONMENT "@POM_ENVIRONMENT@" LABELS "@POM_LABELS@")
endif()
]=] @ONLY)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

add_subdirectory(unit)
add_subdirectory(geometry)
add_subdirectory(layer)
add_subdirectory(sequencer)
add_subdirectory(rings)
add_subdirectory(harness)
add_subdirectory(scenes)
add_subdirectory(fuzz)
add_subdirectory(apps)
add_subdirectory(shader)
add_subdirectory(raster)
add_subdirectory(fragment)
add_subdirectory(samples)
add_subdirectory(parallel)
add_subdirectory(cli)
