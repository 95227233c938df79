# Real-application tests: gfxreconstruct trace replays and vkcube, each run natively and
# through VK_LAYER_POMEGRANATE_sort_everywhere on one shared Xvfb, with the chosen frames
# required to be identical. All carry the CTest label `apps` (run them alone with
# `ctest -L apps`); POMEGRANATE_APP_TESTS=OFF leaves them out.
#
# The helpers these tests need are tools of their own, built with the layer:
# tools/frame_dump (a layer that writes presented frames: vkcube has no screenshot
# option) and tools/image_compare (BMP/PNG to alpha-free PNG, exact comparison, diff
# image).
option(POMEGRANATE_APP_TESTS "Register the vkcube and gfxreconstruct trace tests (need Xvfb)" ON)
# Traces come from two places: the three the demo uses are in the repository
# (tests/data/traces, so that a plain clone runs alone), the others in the shared trace
# set, used when it is there.
# The environment's POMEGRANATE_TRACES_DIR, when set at the first configure, names it too.
if(DEFINED ENV{POMEGRANATE_TRACES_DIR})
  set(pom_default_traces_dir "$ENV{POMEGRANATE_TRACES_DIR}")
else()
  set(pom_default_traces_dir "${CMAKE_SOURCE_DIR}/../shared/traces")
endif()
set(POMEGRANATE_TRACES_DIR "${pom_default_traces_dir}" CACHE PATH
    "Directory holding the shared gfxreconstruct traces (*.gfxr) replayed by the application tests")
set(POM_BUNDLED_TRACES_DIR "${CMAKE_SOURCE_DIR}/tests/data/traces")
# AddressSanitizer and UBSan make the layer's replays several times slower (measured: the
# heavy traces passed 240 s in pomegranate mode under the sanitizers on 2 shared cores).
if(POMEGRANATE_SANITIZE)
  set(POM_APPS_DEFAULT_RUN_TIMEOUT 900)
else()
  set(POM_APPS_DEFAULT_RUN_TIMEOUT 240)
endif()
set(POMEGRANATE_APPS_RUN_TIMEOUT ${POM_APPS_DEFAULT_RUN_TIMEOUT} CACHE STRING
    "Seconds one application run (a replay or a vkcube run) may take before it counts as hung")

# Everything the application tests load or run, for `--target pom_apps_test_deps`.
add_custom_target(pom_apps_test_deps)
add_dependencies(pom_apps_test_deps VkLayer_pomegranate VkLayer_pomegranate_frame_dump pom_image_compare)

if(NOT POMEGRANATE_APP_TESTS)
  return()
endif()

find_program(POM_BASH bash REQUIRED)
find_program(POM_XVFB Xvfb)
find_program(POM_GFXRECON_REPLAY gfxrecon-replay)
find_program(POM_VKCUBE vkcube)
if(NOT POM_XVFB)
  message(WARNING "Xvfb not found (Debian package xvfb): application tests not registered")
  return()
endif()

# The layer under test. Overridable only to check the tests themselves against another
# layer (e.g. VK_LAYER_KHRONOS_validation from /usr/share/vulkan/explicit_layer.d).
set(POMEGRANATE_APPS_LAYER "VK_LAYER_POMEGRANATE_sort_everywhere" CACHE STRING
    "Layer the application tests run through (normally VK_LAYER_POMEGRANATE_sort_everywhere)")
set(POMEGRANATE_APPS_LAYER_PATH "${CMAKE_BINARY_DIR}/icd_json" CACHE PATH
    "Directory with the manifest of POMEGRANATE_APPS_LAYER")
mark_as_advanced(POMEGRANATE_APPS_LAYER POMEGRANATE_APPS_LAYER_PATH)
set(POM_APPS_LAYER "${POMEGRANATE_APPS_LAYER}")
set(POM_APPS_LAYER_PATH "${POMEGRANATE_APPS_LAYER_PATH}")
set(POM_APPS_IMAGE_TOOL "$<TARGET_FILE:pom_image_compare>")
set(POM_APPS_XVFB_STATE "${CMAKE_CURRENT_BINARY_DIR}/xvfb")
set(POM_APPS_WORK "${CMAKE_CURRENT_BINARY_DIR}/work")
set(POM_APPS_ARTIFACTS "${CMAKE_BINARY_DIR}/test-artifacts/apps")
# A test runs two application runs plus conversions; CTest's limit is the backstop
# behind each run's own `timeout`.
math(EXPR POM_APPS_TEST_TIMEOUT "2 * ${POMEGRANATE_APPS_RUN_TIMEOUT} + 60")
set(POM_APPS_ENV ${POMEGRANATE_TEST_ENV} "XDG_RUNTIME_DIR=${POM_APPS_XVFB_STATE}/xdg-runtime")
# In a sanitizer build the layers are ASan-instrumented but vkcube and gfxrecon-replay
# are not: the scripts preload ASan's runtime (POMEGRANATE_ASAN_RUNTIME, tests/CMakeLists.txt)
# into the application runs.
if(POMEGRANATE_ASAN_RUNTIME)
  list(APPEND POM_APPS_ENV "POM_APPS_PRELOAD=${POMEGRANATE_ASAN_RUNTIME}")
endif()

# One Xvfb for all application tests.
add_test(NAME apps.xvfb.start
         COMMAND "${POM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/xvfb_fixture.sh" start --state-dir "${POM_APPS_XVFB_STATE}")
add_test(NAME apps.xvfb.stop
         COMMAND "${POM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/xvfb_fixture.sh" stop --state-dir "${POM_APPS_XVFB_STATE}")
set_tests_properties(apps.xvfb.start PROPERTIES FIXTURES_SETUP pom_apps_xvfb LABELS apps TIMEOUT 120)
set_tests_properties(apps.xvfb.stop PROPERTIES FIXTURES_CLEANUP pom_apps_xvfb LABELS apps TIMEOUT 60)

# Extra arguments are added to the test's environment.
function(pom_set_app_test_properties test_name)
  set_tests_properties(${test_name} PROPERTIES
    FIXTURES_REQUIRED pom_apps_xvfb
    LABELS apps
    TIMEOUT ${POM_APPS_TEST_TIMEOUT}
    ENVIRONMENT "${POM_APPS_ENV};${ARGN}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

# --- gfxreconstruct traces --------------------------------------------------------------
# Frames compared per trace (1-based): first, middle and last; vkmark gets one frame in
# each of its scenes. Native replay times on the 2-core dev machine are 0.4 s to 4 s
# per trace, so all fourteen fit comfortably.
set(POM_TRACE_FRAMES
  "vkcube_50f=1,25,50"
  "vkd3d_gears_40f=1,20,40"
  "vkmark_6scenes=1,60,100,125,150,162,200,248"
  "sw_triangle_30f=1,15,30"
  "sw_trianglevulkan13=1,10,20"
  "sw_pipelines=1,10,20"
  "sw_pushconstants=1,10,20"
  "sw_texture=1,10,20"
  "sw_stencilbuffer=1,10,20"
  "sw_offscreen=1,10,20"
  "sw_gears=1,10,20"
  "sw_dynamicrendering=1,10,20"
  "sw_multisampling=1,10,20"
  "sw_computeparticles=1,4,8")

cmake_path(ABSOLUTE_PATH POMEGRANATE_TRACES_DIR NORMALIZE OUTPUT_VARIABLE POM_TRACES_DIR)
# Where each trace is: the repository's copy first, then the shared set. With no shared
# set at all, its traces are skipped (one configure line and one skipped test say which);
# a shared set that lacks one of them still gets that trace's test, which then fails
# saying so: an incomplete shared/ checkout should not pass quietly.
set(POM_AVAILABLE_TRACE_FRAMES "")
set(POM_SKIPPED_TRACES "")
foreach(entry IN LISTS POM_TRACE_FRAMES)
  string(REPLACE "=" ";" entry_parts "${entry}")
  list(GET entry_parts 0 trace_name)
  if(EXISTS "${POM_BUNDLED_TRACES_DIR}/${trace_name}.gfxr")
    set(POM_TRACE_FILE_${trace_name} "${POM_BUNDLED_TRACES_DIR}/${trace_name}.gfxr")
  elseif(IS_DIRECTORY "${POM_TRACES_DIR}")
    set(POM_TRACE_FILE_${trace_name} "${POM_TRACES_DIR}/${trace_name}.gfxr")
  else()
    list(APPEND POM_SKIPPED_TRACES ${trace_name})
    continue()
  endif()
  list(APPEND POM_AVAILABLE_TRACE_FRAMES "${entry}")
endforeach()
if(POM_SKIPPED_TRACES)
  list(LENGTH POM_SKIPPED_TRACES skipped_count)
  list(JOIN POM_SKIPPED_TRACES ", " skipped_names)
  set(POM_SKIPPED_TRACES_LINE
      "${skipped_count} traces skipped, no shared trace set at ${POM_TRACES_DIR} (set POMEGRANATE_TRACES_DIR): ${skipped_names}")
  message(STATUS "Application tests: ${POM_SKIPPED_TRACES_LINE}")
endif()
if(NOT POM_GFXRECON_REPLAY)
  message(WARNING "gfxrecon-replay not found (Debian package gfxreconstruct): trace tests not registered")
else()
  if(POM_SKIPPED_TRACES)
    # CTest lists it among the tests that did not run, with the reason in its output.
    add_test(NAME apps.trace.skipped
             COMMAND "${POM_BASH}" -c "echo \"trace tests: $1\"; exit 77" skipped "${POM_SKIPPED_TRACES_LINE}")
    set_tests_properties(apps.trace.skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS apps)
  endif()
  foreach(entry IN LISTS POM_AVAILABLE_TRACE_FRAMES)
    string(REPLACE "=" ";" entry_parts "${entry}")
    list(GET entry_parts 0 trace_name)
    list(GET entry_parts 1 trace_frames)
    set(test_name "apps.trace.${trace_name}")
    add_test(NAME ${test_name}
             COMMAND "${POM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/run_trace_test.sh"
                     --trace "${POM_TRACE_FILE_${trace_name}}"
                     --frames "${trace_frames}"
                     --layers "${POM_APPS_LAYER}"
                     --layer-path "${POM_APPS_LAYER_PATH}"
                     --image-tool "${POM_APPS_IMAGE_TOOL}"
                     --xvfb-state "${POM_APPS_XVFB_STATE}"
                     --work-dir "${POM_APPS_WORK}/trace.${trace_name}"
                     --artifact-dir "${POM_APPS_ARTIFACTS}/trace.${trace_name}"
                     --timeout "${POMEGRANATE_APPS_RUN_TIMEOUT}")
    # Capture and replay only: every command buffer recorded by the layer, replayed to
    # the driver (the foundation under the machine).
    pom_set_app_test_properties(${test_name} POMEGRANATE_MODE=capture)
  endforeach()

    # On a CPU whose rsqrtps the layer cannot tabulate, it says so (machine/host_rsqrt.h,
  # kHostRsqrtUntabulated) and its sRGB encode may be 1 LSB from lavapipe's: only then
  # may frames of the pomegranate-mode runs differ, by 1 LSB.
  set(POM_APPS_HOST_RSQRT_UNTABULATED "this CPU's rsqrtps cannot be tabulated")

  # The same traces rendered in pomegranate mode: render passes the layer supports go
  # through the Pomegranate machine, the others (multisampling) through the fallback;
  # every frame must still be identical, and the statistics must show that the machine
  # rendered every pass (the multisampling trace's all fall back, vkd3d_gears' swapchain
  # pass too).
  # The machine is 10-60x slower than lavapipe, so to keep the suite within its time on 2
  # cores the 20-frame Sascha Willems traces replay their first 10 frames here (all 20 in
  # capture mode above), and sw_computeparticles, which adds up 262144 point sprites (17
  # million fragments, about a minute) a frame, replays frame 1 only.
  foreach(entry IN LISTS POM_AVAILABLE_TRACE_FRAMES)
    string(REPLACE "=" ";" entry_parts "${entry}")
    list(GET entry_parts 0 trace_name)
    list(GET entry_parts 1 trace_frames)
    set(test_name "apps.pomegranate.trace.${trace_name}")
    set(extra_args --layer-passes all --one-lsb-if "${POM_APPS_HOST_RSQRT_UNTABULATED}")
    if(trace_name STREQUAL "sw_multisampling")
      set(extra_args --layer-passes none)
    elseif(trace_name STREQUAL "vkd3d_gears_40f")
      # Its third pass a frame draws into the lone B8G8R8A8 swapchain image without depth,
      # which llvmpipe may draw on its linear path: that pass goes to the driver (issue 16
      # item 1, docs/end-to-end.md); the other 80 must reach the machine.
      set(extra_args --layer-passes at-least:80 --one-lsb-if "${POM_APPS_HOST_RSQRT_UNTABULATED}")
    elseif(trace_frames STREQUAL "1,10,20")
      set(trace_frames "1,5,10")
      list(APPEND extra_args --last-frame 10)
    elseif(trace_name STREQUAL "sw_computeparticles")
      set(trace_frames "1")
      list(APPEND extra_args --last-frame 1)
    endif()
    add_test(NAME ${test_name}
             COMMAND "${POM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/run_trace_test.sh"
                     --trace "${POM_TRACE_FILE_${trace_name}}"
                     --frames "${trace_frames}"
                     --layers "${POM_APPS_LAYER}"
                     --layer-path "${POM_APPS_LAYER_PATH}"
                     --image-tool "${POM_APPS_IMAGE_TOOL}"
                     --xvfb-state "${POM_APPS_XVFB_STATE}"
                     --work-dir "${POM_APPS_WORK}/pomegranate.trace.${trace_name}"
                     --artifact-dir "${POM_APPS_ARTIFACTS}/pomegranate.trace.${trace_name}"
                     --timeout "${POMEGRANATE_APPS_RUN_TIMEOUT}"
                     ${extra_args})
    pom_set_app_test_properties(${test_name} POMEGRANATE_MODE=pomegranate)
  endforeach()

  # Our own Vulkan usage must be validation-clean: the validation layer sits below ours,
  # so it sees only the layer's calls (the replay's own invalid usage, such as resetting
  # a pending command buffer, never reaches it). The layer runs in its default mode,
  # pomegranate: the machine's own dispatches, rings and display pass are checked. Three
  # frames each: the first creates everything, the later ones reuse it.
  foreach(trace_name IN ITEMS vkcube_50f sw_texture sw_dynamicrendering sw_offscreen)
    if(NOT DEFINED POM_TRACE_FILE_${trace_name})
      continue()  # in the skipped line above
    endif()
    set(test_name "apps.validation.${trace_name}")
    add_test(NAME ${test_name}
             COMMAND "${POM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/run_trace_test.sh"
                     --trace "${POM_TRACE_FILE_${trace_name}}"
                     --frames 1,3
                     --last-frame 3
                     --layers "${POM_APPS_LAYER}:VK_LAYER_KHRONOS_validation"
                     --layer-path "${POM_APPS_LAYER_PATH}"
                     --image-tool "${POM_APPS_IMAGE_TOOL}"
                     --xvfb-state "${POM_APPS_XVFB_STATE}"
                     --work-dir "${POM_APPS_WORK}/validation.${trace_name}"
                     --artifact-dir "${POM_APPS_ARTIFACTS}/validation.${trace_name}"
                     --timeout "${POMEGRANATE_APPS_RUN_TIMEOUT}"
                     --forbid "Validation (Error|Warning)"
                     --layer-passes all
                     --one-lsb-if "${POM_APPS_HOST_RSQRT_UNTABULATED}")
    pom_set_app_test_properties(${test_name})
  endforeach()
endif()

# --- vkcube -----------------------------------------------------------------------------
# vkcube advances its rotation by a fixed step per frame (not by time), so frame N is the
# same in every run; apps.vkcube.deterministic keeps that checked, and runs first.
set(POM_VKCUBE_FRAME_COUNT 60)
set(POM_VKCUBE_DUMP_FRAMES "1,30,60")
if(NOT POM_VKCUBE)
  message(WARNING "vkcube not found (Debian package vulkan-tools): vkcube tests not registered")
else()
  foreach(mode IN ITEMS deterministic layer)
    set(test_name "apps.vkcube.${mode}")
    add_test(NAME ${test_name}
             COMMAND "${POM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/run_vkcube_test.sh"
                     --mode ${mode}
                     --frame-count ${POM_VKCUBE_FRAME_COUNT}
                     --dump-frames "${POM_VKCUBE_DUMP_FRAMES}"
                     --frame-dump-path "${POM_FRAME_DUMP_MANIFEST_DIR}"
                     --layers "${POM_APPS_LAYER}"
                     --layer-path "${POM_APPS_LAYER_PATH}"
                     --image-tool "${POM_APPS_IMAGE_TOOL}"
                     --xvfb-state "${POM_APPS_XVFB_STATE}"
                     --work-dir "${POM_APPS_WORK}/vkcube.${mode}"
                     --artifact-dir "${POM_APPS_ARTIFACTS}/vkcube.${mode}"
                     --timeout "${POMEGRANATE_APPS_RUN_TIMEOUT}")
    pom_set_app_test_properties(${test_name})
  endforeach()
  set_tests_properties(apps.vkcube.layer PROPERTIES DEPENDS apps.vkcube.deterministic)
endif()

# --- a clone with nothing beside it -----------------------------------------------------
# The repository alone runs the demo's traces and the samples (tests/data/traces): a
# clone of HEAD in an empty folder configures, registers those trace tests, says which
# shared traces it skipped, and renders the demo's first trace and a sample identically.
find_program(POM_GIT git)
if(POM_GIT AND POM_GFXRECON_REPLAY)
  add_test(NAME apps.clone_alone
           COMMAND "${POM_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/clone_test.sh"
                   --source "${CMAKE_SOURCE_DIR}"
                   --launcher "${CMAKE_BINARY_DIR}/bin/pomegranate"
                   --sample "$<TARGET_FILE:pom_sample_march>"
                   --image-tool "${POM_APPS_IMAGE_TOOL}"
                   --work-dir "${POM_APPS_WORK}/clone_alone")
  pom_set_app_test_properties(apps.clone_alone)
  set_tests_properties(apps.clone_alone PROPERTIES SKIP_RETURN_CODE 77)
else()
  message(WARNING "git or gfxrecon-replay missing: apps.clone_alone not registered")
endif()

# --- piglit through zink through the layer ---------------------------------------------
# OpenGL tests nobody here wrote (tools/piglit/ci_tests.txt): each result through the
# layer must equal the native one; the census of where the passes went is printed.
find_program(POM_PYTHON3 python3)
if(POM_PYTHON3)
  add_test(NAME apps.piglit.ci
           COMMAND "${POM_PYTHON3}" "${CMAKE_SOURCE_DIR}/tools/piglit/piglit_census.py" --set ci
                   --build "${CMAKE_BINARY_DIR}" --skip-missing)
  set_tests_properties(apps.piglit.ci PROPERTIES LABELS apps TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
