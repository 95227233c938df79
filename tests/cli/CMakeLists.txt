# Tests of the `pomegranate` command (tools/pomegranate) through the built launcher:
# invocations and the report (label unit), and the command on real programs and the
# repository's vkcube trace (label apps; the command starts its own Xvfb when there is no
# display).
set(POM_CLI_TEST "${CMAKE_CURRENT_SOURCE_DIR}/test_pomegranate_cli.py")
set(POM_CLI_LAUNCHER "${CMAKE_BINARY_DIR}/bin/pomegranate")

add_test(NAME cli.usage COMMAND ${Python3_EXECUTABLE} "${POM_CLI_TEST}" --launcher "${POM_CLI_LAUNCHER}")
set_tests_properties(cli.usage PROPERTIES LABELS unit TIMEOUT 120)

find_program(POM_CLI_XVFB Xvfb)
find_program(POM_CLI_VKCUBE vkcube)
find_program(POM_CLI_REPLAY gfxrecon-replay)
if(POMEGRANATE_APP_TESTS AND POM_CLI_XVFB AND POM_CLI_VKCUBE AND POM_CLI_REPLAY)
  add_test(NAME apps.cli.programs COMMAND ${Python3_EXECUTABLE} "${POM_CLI_TEST}" --launcher "${POM_CLI_LAUNCHER}" --apps)
  set(cli_env "")
  if(POMEGRANATE_ASAN_RUNTIME)
    set(cli_env "POM_APPS_PRELOAD=${POMEGRANATE_ASAN_RUNTIME}")
  endif()
  set_tests_properties(apps.cli.programs PROPERTIES LABELS apps TIMEOUT 900 ENVIRONMENT "${cli_env}")
elseif(POMEGRANATE_APP_TESTS)
  message(WARNING "Xvfb, vkcube or gfxrecon-replay missing (Debian packages xvfb, vulkan-tools, gfxreconstruct): "
                  "apps.cli.programs not registered")
endif()
