# Behaviour of the layer through the Vulkan loader, in capture mode and in passthrough
# mode, plus the settings error path seen from a real process.
add_executable(pom_layer_tests vulkan_fixture.cpp layer_behaviour_test.cpp)
target_link_libraries(pom_layer_tests PRIVATE Vulkan::Vulkan GTest::gtest_main Threads::Threads)
add_dependencies(pom_layer_tests VkLayer_pomegranate)

foreach(mode capture passthrough)
  pom_discover_tests(pom_layer_tests PREFIX "${mode}/" LABELS layer
                     ENVIRONMENT ${POMEGRANATE_TEST_ENV} POMEGRANATE_MODE=${mode})
endforeach()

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
