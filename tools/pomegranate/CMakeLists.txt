# The `pomegranate` command (tools/pomegranate/pomegranate_cli, Python standard library
# only): `run`, `compare` and `report`. Two launchers are generated from pomegranate.in:
# build/bin/pomegranate, which names the build tree's layer, helpers and the source
# tree's Python, and the installed bin/pomegranate, which names them relative to itself.
set(POM_CLI_SOURCES
  pomegranate_cli/__init__.py
  pomegranate_cli/main.py
  pomegranate_cli/errors.py
  pomegranate_cli/settings.py
  pomegranate_cli/launch.py
  pomegranate_cli/display.py
  pomegranate_cli/progress.py
  pomegranate_cli/summary.py
  pomegranate_cli/run_command.py
  pomegranate_cli/compare_command.py
  pomegranate_cli/report_command.py)
set(POM_REPORT_SOURCES
  ../report/paper.py ../report/plots.py ../report/pngdiff.py ../report/report.py
  ../report/runstats.py ../report/scaling.py ../report/svg.py ../report/tables.py)

# Build tree.
set(POM_CLI_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(POM_REPORT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../report")
set(POM_LAYER_MANIFEST_DIR "${CMAKE_BINARY_DIR}/icd_json")
set(POM_FRAME_DUMP_DIR "${POM_FRAME_DUMP_MANIFEST_DIR}")
set(POM_IMAGE_TOOL "$<TARGET_FILE:pom_image_compare>")
configure_file(pomegranate.in "${CMAKE_CURRENT_BINARY_DIR}/pomegranate.build.tmp" @ONLY)
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/bin/pomegranate" INPUT "${CMAKE_CURRENT_BINARY_DIR}/pomegranate.build.tmp"
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
# What `pomegranate` runs, so that building it builds them.
add_custom_target(pomegranate_command ALL DEPENDS VkLayer_pomegranate VkLayer_pomegranate_frame_dump pom_image_compare)

# Installation: every location relative to <prefix>/bin.
set(bin "/${CMAKE_INSTALL_BINDIR}")
file(RELATIVE_PATH POM_CLI_DIR "${bin}" "/${CMAKE_INSTALL_DATADIR}/pomegranate/cli")
file(RELATIVE_PATH POM_REPORT_DIR "${bin}" "/${CMAKE_INSTALL_DATADIR}/pomegranate/report")
file(RELATIVE_PATH POM_LAYER_MANIFEST_DIR "${bin}" "/${CMAKE_INSTALL_DATADIR}/vulkan/explicit_layer.d")
file(RELATIVE_PATH POM_FRAME_DUMP_DIR "${bin}" "/${CMAKE_INSTALL_DATADIR}/pomegranate/layers")
file(RELATIVE_PATH POM_IMAGE_TOOL "${bin}" "/${CMAKE_INSTALL_LIBEXECDIR}/pomegranate/pom_image_compare")
configure_file(pomegranate.in "${CMAKE_CURRENT_BINARY_DIR}/install/pomegranate" @ONLY)
install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/install/pomegranate" DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES ${POM_CLI_SOURCES} DESTINATION "${CMAKE_INSTALL_DATADIR}/pomegranate/cli/pomegranate_cli")
install(FILES ${POM_REPORT_SOURCES} DESTINATION "${CMAKE_INSTALL_DATADIR}/pomegranate/report")
