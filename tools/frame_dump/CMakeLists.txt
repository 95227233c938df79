# VK_LAYER_POMEGRANATE_frame_dump: a layer that writes presented frames to PNG files
# (vkcube has no screenshot option), for the application tests and `pomegranate compare`.
# Its manifest is generated into a directory of its own in the build tree, so
# VK_ADD_LAYER_PATH can name exactly it; installed, it goes to share/pomegranate/layers
# (not explicit_layer.d: it is the command's helper, not a layer to list system-wide).
find_package(PNG REQUIRED)

add_library(VkLayer_pomegranate_frame_dump MODULE frame_dump_layer.cpp frame_png.cpp)
target_link_libraries(VkLayer_pomegranate_frame_dump PRIVATE Vulkan::Headers PNG::PNG Threads::Threads)
# Only vkNegotiateLoaderLayerInterfaceVersion is exported; everything else is reached
# through the pointers it hands the loader.
set_target_properties(VkLayer_pomegranate_frame_dump PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(VkLayer_pomegranate_frame_dump PRIVATE "LINKER:--no-undefined")

set(POM_FRAME_DUMP_MANIFEST_DIR "${CMAKE_CURRENT_BINARY_DIR}/manifest" CACHE INTERNAL
    "Build-tree directory of the frame-dump layer's manifest")
set(POM_FRAME_DUMP_LIBRARY_PATH "$<TARGET_FILE:VkLayer_pomegranate_frame_dump>")
configure_file(VkLayer_pomegranate_frame_dump.json.in
               "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate_frame_dump.json.tmp" @ONLY)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/manifest/VkLayer_pomegranate_frame_dump.json"
     INPUT "${CMAKE_CURRENT_BINARY_DIR}/VkLayer_pomegranate_frame_dump.json.tmp")

# Installed: the manifest names the library relative to itself (as icd_json/ does).
set(manifest_dir "/${CMAKE_INSTALL_DATADIR}/pomegranate/layers")
file(RELATIVE_PATH POM_FRAME_DUMP_LIBRARY_PATH "${manifest_dir}"
     "/${CMAKE_INSTALL_LIBDIR}/pomegranate/libVkLayer_pomegranate_frame_dump.so")
configure_file(VkLayer_pomegranate_frame_dump.json.in
               "${CMAKE_CURRENT_BINARY_DIR}/install/VkLayer_pomegranate_frame_dump.json" @ONLY)
install(TARGETS VkLayer_pomegranate_frame_dump LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/pomegranate")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/VkLayer_pomegranate_frame_dump.json"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/pomegranate/layers")
