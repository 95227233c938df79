# Layer manifests: one in the build tree pointing at the built library (so that
# VK_ADD_LAYER_PATH=build/icd_json works right after a build), one for installation
# pointing at the installed library.
set(POMEGRANATE_LAYER_LIBRARY_PATH "$<TARGET_FILE:VkLayer_pomegranate>")
configure_file(VkLayer_pomegranate.json.in "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate.json.tmp" @ONLY)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate.json"
     INPUT "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate.json.tmp")

include(GNUInstallDirs)
set(POMEGRANATE_LAYER_LIBRARY_PATH "${CMAKE_INSTALL_FULL_LIBDIR}/libVkLayer_pomegranate.so")
configure_file(VkLayer_pomegranate.json.in "${CMAKE_CURRENT_BINARY_DIR}/install/VkLayer_pomegranate.json" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/VkLayer_pomegranate.json"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/vulkan/explicit_layer.d")
