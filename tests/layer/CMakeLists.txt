# Behaviour of the layer through the Vulkan loader, in capture mode and in passthrough
# mode, plus the settings error path seen from a real process.
add_executable(pom_layer_tests vulkan_fixture.cpp layer_behaviour_test.cpp)
target_link_libraries(pom_layer_tests PRIVATE Vulkan::Vulkan GTest::gtest_main Threads::Threads)
add_dependencies(pom_layer_tests VkLayer_pomegranate)

foreach(mode capture passthrough)
  pom_discover_tests(pom_layer_tests PREFIX "${mode}/" LABELS layer
                     ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=${mode})
endforeach()

# The device destroyed right after a fence wait, with validation below the layer, also in
# the default mode (whose device tears down the machine's objects too).
add_test(NAME pomegranate/Replay.DestroyingTheDeviceRightAfterAFenceWaitIsValidationClean
  COMMAND pom_layer_tests --gtest_filter=Replay.DestroyingTheDeviceRightAfterAFenceWaitIsValidationClean)
set_tests_properties(pomegranate/Replay.DestroyingTheDeviceRightAfterAFenceWaitIsValidationClean PROPERTIES
  ENVIRONMENT "${POMEGRANATE_TEST_ENV};POMEGRANATE_MODE=pomegranate" LABELS layer)

# An invalid setting is reported with the variable's name and the default taken.
add_test(NAME settings/InvalidValueIsLogged
  COMMAND pom_layer_tests --gtest_filter=LayerLoader.LayerIsListedAndInstancesChain)
set_tests_properties(settings/InvalidValueIsLogged PROPERTIES
  ENVIRONMENT "${POMEGRANATE_TEST_ENV};POMEGRANATE_PIPELINES=many"
  PASS_REGULAR_EXPRESSION "pomegranate: error: POMEGRANATE_PIPELINES='many' is invalid \\(expected an integer from 1 to 64\\); using the default 4"
  LABELS layer)

# `cmake --install` into a scratch prefix gives a manifest the loader can use from there.
add_test(NAME install/LayerLoadsFromInstallPrefix
  COMMAND "${CMAKE_COMMAND}"
          -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
          -DTEST_BINARY=$<TARGET_FILE:pom_layer_tests>
          -P "${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake")
set_tests_properties(install/LayerLoadsFromInstallPrefix PROPERTIES
  ENVIRONMENT "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" LABELS layer)

# The acceptance check of the README: through the layer, vulkaninfo exits 0 and lists it;
# the layer's own info line proves it was loaded into the chain, not just found.
find_program(POM_VULKANINFO vulkaninfo)
if(POM_VULKANINFO)
  set(vulkaninfo_env ${POMEGRANATE_TEST_ENV} VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere
      POMEGRANATE_LOG=info XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR})
  if(POMEGRANATE_ASAN_RUNTIME)
    list(APPEND vulkaninfo_env LD_PRELOAD=${POMEGRANATE_ASAN_RUNTIME} ASAN_OPTIONS=detect_leaks=0)
  endif()
  add_test(NAME vulkaninfo/ListsTheLayer
    COMMAND sh -c "\"$0\" --summary > vulkaninfo.log 2>&1; status=$?; cat vulkaninfo.log; \
[ $status -eq 0 ] && grep -q 'VK_LAYER_POMEGRANATE_sort_everywhere.*Pomegranate' vulkaninfo.log && \
grep -q 'pomegranate: info: mode' vulkaninfo.log && \
! grep -q 'pomegranate: error' vulkaninfo.log" "${POM_VULKANINFO}")
  set_tests_properties(vulkaninfo/ListsTheLayer PROPERTIES
    ENVIRONMENT "${vulkaninfo_env}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    LABELS layer)
else()
  message(WARNING "vulkaninfo not found (Debian package vulkan-tools): vulkaninfo/ListsTheLayer not registered")
endif()

# The render-pass planner and the object tracking of pomegranate mode, on command lists
# and objects made through the layer's own code run in-process on top of the loader
# (in_process_layer.h), with the validation layer below it.
pomegranate_compile_shaders(pom_plan_test_shaders "${CMAKE_CURRENT_BINARY_DIR}/shaders"
  shaders/plan.vert
  shaders/plan.frag)
add_executable(pom_render_pass_plan_tests
  attachment_moves_test.cpp
  in_process_layer.cpp
  plan_test_objects.cpp
  render_pass_plan_test.cpp
  usage_patch_test.cpp)
add_dependencies(pom_render_pass_plan_tests pom_plan_test_shaders)
target_include_directories(pom_render_pass_plan_tests PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/shaders")
target_link_libraries(pom_render_pass_plan_tests PRIVATE pom_layer_core Vulkan::Vulkan GTest::gtest_main)
pom_discover_tests(pom_render_pass_plan_tests PREFIX "pomegranate/" LABELS layer
                   ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=pomegranate)
