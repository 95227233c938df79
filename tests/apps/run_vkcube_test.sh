#!/usr/bin/env bash
# vkcube tests on the fixture's Xvfb. vkcube (Debian vulkan-tools) has no screenshot
# option, so the layer VK_LAYER_POMEGRANATE_frame_dump (tools/frame_dump) writes the chosen
# presented frames as PNGs; it is the only layer in a native run and sits below the
# layer under test in a layer run, so it sees what reaches the driver's present.
#
#   --mode deterministic  two native runs must give identical frames (vkcube advances
#                         its spin by a fixed step per frame, not by time; this test
#                         keeps that assumption checked)
#   --mode layer          a native run and a run through --layers must be identical
#
#   run_vkcube_test.sh --mode deterministic|layer --frame-count N --dump-frames 1,25,50
#                      --frame-dump-path DIR --layers LAYER[:LAYER...]
#                      --layer-path DIR[:DIR...] --image-tool PATH --xvfb-state DIR
#                      --work-dir DIR --artifact-dir DIR --timeout SECONDS
set -euo pipefail

POM_LOG_TAG="vkcube_test"
# shellcheck source=apps_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/apps_common.sh"

readonly FRAME_DUMP_LAYER="VK_LAYER_POMEGRANATE_frame_dump"

mode="" frame_count="" dump_frames="" frame_dump_path="" layers="" layer_path="" image_tool="" xvfb_state=""
work_dir="" artifact_dir="" timeout_s=""
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option $1 needs a value"
  case "$1" in
    --mode) mode="$2" ;;
    --frame-count) frame_count="$2" ;;
    --dump-frames) dump_frames="$2" ;;
    --frame-dump-path) frame_dump_path="$2" ;;
    --layers) layers="$2" ;;
    --layer-path) layer_path="$2" ;;
    --image-tool) image_tool="$2" ;;
    --xvfb-state) xvfb_state="$2" ;;
    --work-dir) work_dir="$2" ;;
    --artifact-dir) artifact_dir="$2" ;;
    --timeout) timeout_s="$2" ;;
    *) die "unknown option $1" ;;
  esac
  shift 2
done
for required in mode frame_count dump_frames frame_dump_path image_tool xvfb_state work_dir artifact_dir timeout_s; do
  [ -n "${!required}" ] || die "--${required//_/-} is required"
done
case "$mode" in
  deterministic) ;;
  layer) { [ -n "$layers" ] && [ -n "$layer_path" ]; } || die "--mode layer needs --layers and --layer-path" ;;
  *) die "--mode must be deterministic or layer, got '$mode'" ;;
esac
[[ "$frame_count" =~ ^[0-9]+$ ]] || die "--frame-count must be a number, got '$frame_count'"
[[ "$dump_frames" =~ ^[0-9]+(,[0-9]+)*$ ]] || die "--dump-frames must be a comma-separated list, got '$dump_frames'"
[ -f "$frame_dump_path/VkLayer_pomegranate_frame_dump.json" ] ||
  die "no frame-dump layer manifest in $frame_dump_path (build target VkLayer_pomegranate_frame_dump)"
[ -x "$image_tool" ] || die "image tool $image_tool not built (build target pom_image_compare)"
require_command vkcube "Debian package vulkan-tools"
require_command timeout "Debian package coreutils"

use_fixture_display "$xvfb_state"
ensure_runtime_dir
POM_LOG_TAG="vkcube_test[$mode]"

rm -rf "$work_dir" "$artifact_dir"
mkdir -p "$work_dir"
log "vkcube --c $frame_count, dumping frames $dump_frames, display $DISPLAY"

# run_vkcube LABEL EXTRA_LAYERS EXTRA_LAYER_PATH: one vkcube run; the frame-dump layer
# is always last (closest to the driver).
run_vkcube() {
  local label="$1" extra_layers="$2" extra_path="$3"
  local out_dir="$work_dir/$label" logfile="$work_dir/$label.log"
  mkdir -p "$out_dir"
  (
    unset VK_LAYER_PATH VK_LOADER_LAYERS_ENABLE
    export VK_ADD_LAYER_PATH="${extra_path:+$extra_path:}$frame_dump_path"
    export VK_INSTANCE_LAYERS="${extra_layers:+$extra_layers:}$FRAME_DUMP_LAYER"
    export POM_FRAME_DUMP_FRAMES="$dump_frames" POM_FRAME_DUMP_DIR="$out_dir" VK_LOADER_DEBUG=error,warn,info
    # The layer's info messages (mode, pipelines) give a failure's log some context.
    [ -z "$extra_layers" ] || export POMEGRANATE_LOG="${POMEGRANATE_LOG:-info}"
    run_timed "$label run" "$timeout_s" "$logfile" vkcube --c "$frame_count"
    echo "$RUN_STATUS $RUN_SECONDS" >"$work_dir/$label.status"
  )
}

failed=0
if [ "$mode" = deterministic ]; then
  label_a=native label_b=native_again
  run_vkcube "$label_a" "" ""
  run_vkcube "$label_b" "" ""
else
  label_a=native label_b=layer
  run_vkcube "$label_a" "" ""
  run_vkcube "$label_b" "$layers" "$layer_path"
fi
read -r status_a seconds_a <"$work_dir/$label_a.status"
read -r status_b seconds_b <"$work_dir/$label_b.status"
show_layer_messages "$work_dir/$label_b.log"
[ "$status_a" -eq 0 ] || { log "FAIL: $label_a run exited with $status_a"; failed=1; }
[ "$status_b" -eq 0 ] || { log "FAIL: $label_b run exited with $status_b"; failed=1; }

check_no_layer_inserted "$work_dir/$label_a.log" "VK_LAYER_POMEGRANATE_sort" || failed=1
check_layers_inserted "$work_dir/$label_a.log" "$FRAME_DUMP_LAYER" || failed=1
if [ "$mode" = layer ]; then
  IFS=':' read -r -a layer_list <<<"$layers"
  check_layers_inserted "$work_dir/$label_b.log" "${layer_list[@]}" "$FRAME_DUMP_LAYER" || failed=1
else
  check_no_layer_inserted "$work_dir/$label_b.log" "VK_LAYER_POMEGRANATE_sort" || failed=1
  check_layers_inserted "$work_dir/$label_b.log" "$FRAME_DUMP_LAYER" || failed=1
fi

IFS=',' read -r -a frame_list <<<"$dump_frames"
for frame in "${frame_list[@]}"; do
  compare_frame "$image_tool" "frame_$frame" \
    "$work_dir/$label_a/frame_$frame.png" "$work_dir/$label_b/frame_$frame.png" \
    "$work_dir" "$artifact_dir" "$label_a" "$label_b" || failed=1
done

log "timings: $label_a ${seconds_a}s, $label_b ${seconds_b}s"
if [ "$failed" -ne 0 ]; then
  keep_logs "$artifact_dir" "$work_dir/$label_a.log" "$work_dir/$label_b.log"
  log "FAILED"
  exit 1
fi
rm -rf "${work_dir:?}/$label_a" "${work_dir:?}/$label_b" "$work_dir"/*.png
log "PASSED: ${#frame_list[@]} frame(s) identical"
