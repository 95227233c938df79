# Layer manifests: one in the build tree pointing at the built library (so that
# VK_ADD_LAYER_PATH=build/icd_json works right after a build), one for installation
# pointing at the installed library.
set(POMEGRANATE_LAYER_LIBRARY_PATH "$<TARGET_FILE:VkLayer_pomegranate>")
configure_file(VkLayer_pomegranate.json.in "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate.json.tmp" @ONLY)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate.json"
     INPUT "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate.json.tmp")

# The installed manifest names the library relative to itself (the loader resolves a
# library_path with a slash against the manifest's directory), so that it stays right for
# any prefix given at install time (cmake --install build --prefix DIR).
include(GNUInstallDirs)
set(manifest_dir "/${CMAKE_INSTALL_DATADIR}/vulkan/explicit_layer.d")
file(RELATIVE_PATH POMEGRANATE_LAYER_LIBRARY_PATH "${manifest_dir}" "/${CMAKE_INSTALL_LIBDIR}/libVkLayer_pomegranate.so")
configure_file(VkLayer_pomegranate.json.in "${CMAKE_CURRENT_BINARY_DIR}/install/VkLayer_pomegranate.json" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/VkLayer_pomegranate.json"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/vulkan/explicit_layer.d")
