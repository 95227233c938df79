#!/usr/bin/env bash
# One gfxreconstruct trace test: replays the trace natively and through the layer under
# test on the fixture's Xvfb, takes gfxrecon-replay screenshots of the chosen frames in
# both, and requires every pair to be identical (RGB, alpha dropped). On a difference
# or failure, the native/layer/diff PNGs and the logs are kept in --artifact-dir.
#
#   run_trace_test.sh --trace FILE --frames 1,10,20 --layers LAYER[:LAYER...]
#                     --layer-path DIR[:DIR...] --image-tool PATH --xvfb-state DIR
#                     --work-dir DIR --artifact-dir DIR --timeout SECONDS
#                     [--forbid REGEX] [--last-frame N] [--layer-passes all|at-least:K|none]
#                     [--one-lsb-if TEXT]
#   --forbid REGEX   fail when a line of the layer run's log matches REGEX (with the
#                    validation layer below ours: "Validation Error").
#   --last-frame N   both replays stop after frame N (a trace too slow to replay whole
#                    through the machine within the suite's time).
#   --layer-passes   what the layer run's POMEGRANATE_STATS must say of the render passes
#                    the layer rendered itself: all of them, at least K, or none (all
#                    through the fallback); a trace test that only ever exercised the fallback would
#                    otherwise pass unnoticed.
#   --one-lsb-if TEXT  when the layer run's log contains TEXT (the layer's own statement
#                    of an inherent difference on this host: sRGB encode on a CPU whose
#                    rsqrtps it cannot tabulate), frames may differ by 1 LSB, and the
#                    log says so; otherwise they must be identical.
#   POM_KEEP_FRAMES=1 keeps the compared PNGs in --work-dir after a pass.
set -euo pipefail

POM_LOG_TAG="trace_test"
# shellcheck source=apps_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/apps_common.sh"

trace="" frames="" layers="" layer_path="" image_tool="" xvfb_state="" work_dir="" artifact_dir="" timeout_s="" forbid=""
last_frame="" layer_passes="" one_lsb_if=""
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option $1 needs a value"
  case "$1" in
    --trace) trace="$2" ;;
    --frames) frames="$2" ;;
    --layers) layers="$2" ;;
    --layer-path) layer_path="$2" ;;
    --image-tool) image_tool="$2" ;;
    --xvfb-state) xvfb_state="$2" ;;
    --work-dir) work_dir="$2" ;;
    --artifact-dir) artifact_dir="$2" ;;
    --timeout) timeout_s="$2" ;;
    --forbid) forbid="$2" ;;
    --last-frame) last_frame="$2" ;;
    --layer-passes) layer_passes="$2" ;;
    --one-lsb-if) one_lsb_if="$2" ;;
    *) die "unknown option $1" ;;
  esac
  shift 2
done
for required in trace frames layers layer_path image_tool xvfb_state work_dir artifact_dir timeout_s; do
  [ -n "${!required}" ] || die "--${required//_/-} is required"
done
[[ "$frames" =~ ^[0-9]+(,[0-9]+)*$ ]] || die "--frames must be a comma-separated list of frame numbers, got '$frames'"
[ -z "$last_frame" ] || [[ "$last_frame" =~ ^[1-9][0-9]*$ ]] || die "--last-frame must be a frame number, got '$last_frame'"
[ -z "$layer_passes" ] || [[ "$layer_passes" =~ ^(all|at-least:[0-9]+|none)$ ]] ||
  die "--layer-passes must be all, at-least:K or none, got '$layer_passes'"
[ -r "$trace" ] || die "trace $trace not found or unreadable (set POMEGRANATE_TRACES_DIR when configuring)"
[ -x "$image_tool" ] || die "image tool $image_tool not built (build target pom_image_compare)"
require_command gfxrecon-replay "Debian package gfxreconstruct"
require_command timeout "Debian package coreutils"

use_fixture_display "$xvfb_state"
ensure_runtime_dir
POM_LOG_TAG="trace_test[$(basename "$trace" .gfxr)]"

rm -rf "$work_dir" "$artifact_dir"
mkdir -p "$work_dir/native" "$work_dir/layer"
native_log="$work_dir/native.log"
layer_log="$work_dir/layer.log"
log "trace $trace, frames $frames, display $DISPLAY, layers $layers"

# replay DIR LOG: one gfxrecon-replay run with screenshots into DIR. The loader's info
# messages go to the log so the layer checks below can read them.
# With --last-frame N the replay ends when frame N + 1 begins (the measurement range
# excludes its end frame).
stop_args=()
[ -z "$last_frame" ] || stop_args=(--measurement-frame-range "1-$((last_frame + 1))" --quit-after-measurement-range)
replay() {
  local out_dir="$1" logfile="$2" label="$3"
  run_timed "$label replay" "$timeout_s" "$logfile" \
    env VK_LOADER_DEBUG=error,warn,info \
    gfxrecon-replay "${stop_args[@]}" --screenshots "$frames" --screenshot-dir "$out_dir" "$trace"
}

failed=0
# Native: no explicit layers at all, whatever the caller's environment says.
(
  unset VK_INSTANCE_LAYERS VK_ADD_LAYER_PATH VK_LAYER_PATH VK_LOADER_LAYERS_ENABLE
  replay "$work_dir/native" "$native_log" native
  echo "$RUN_STATUS $RUN_SECONDS" >"$work_dir/native.status"
)
read -r native_status native_seconds <"$work_dir/native.status"
(
  export VK_ADD_LAYER_PATH="$layer_path" VK_INSTANCE_LAYERS="$layers"
  # The layer's info messages (mode, pipelines) give a failure's log some context.
  export POMEGRANATE_LOG="${POMEGRANATE_LOG:-info}"
  [ -z "$layer_passes" ] || export POMEGRANATE_STATS="$work_dir/statistics.json"
  replay "$work_dir/layer" "$layer_log" layer
  echo "$RUN_STATUS $RUN_SECONDS" >"$work_dir/layer.status"
)
read -r layer_status layer_seconds <"$work_dir/layer.status"
show_layer_messages "$layer_log"

[ "$native_status" -eq 0 ] || { log "FAIL: native replay exited with $native_status"; failed=1; }
[ "$layer_status" -eq 0 ] || { log "FAIL: layer replay exited with $layer_status"; failed=1; }
check_no_layer_inserted "$native_log" "VK_LAYER_POMEGRANATE" || failed=1
IFS=':' read -r -a layer_list <<<"$layers"
check_layers_inserted "$layer_log" "${layer_list[@]}" || failed=1
# gfxrecon-replay exits 0 even when replayed calls return errors the capture did not
# have; those lines mean the replay diverged.
for logfile in "$native_log" "$layer_log"; do
  if grep -E '^\[gfxrecon\] (ERROR|FATAL)' "$logfile" >/dev/null; then
    log "FAIL: gfxrecon-replay reported errors in $logfile:"
    grep -E '^\[gfxrecon\] (ERROR|FATAL)' "$logfile" | head -5 | sed 's/^/    /'
    failed=1
  fi
done

if [ -n "$forbid" ] && grep -E "$forbid" "$layer_log" >/dev/null; then
  log "FAIL: the layer run's log has $(grep -cE "$forbid" "$layer_log") line(s) matching '$forbid', first ones:"
  grep -E "$forbid" "$layer_log" | head -5 | cut -c1-400 | sed 's/^/    /'
  failed=1
fi

# The statistics' summary: "rendered_by_layer": K (render_statistics.cpp writes it).
if [ -n "$layer_passes" ]; then
  stats="$work_dir/statistics.json"
  by_layer="$(grep -o '"rendered_by_layer": *[0-9]*' "$stats" 2>/dev/null | head -1 | grep -o '[0-9]*$' || true)"
  by_driver="$(grep -o '"rendered_by_driver": *[0-9]*' "$stats" 2>/dev/null | head -1 | grep -o '[0-9]*$' || true)"
  if [ -z "$by_layer" ]; then
    log "FAIL: the layer run wrote no statistics summary to $stats"
    failed=1
  elif [ "$layer_passes" = all ] && { [ "${by_driver:-1}" -ne 0 ] || [ "$by_layer" -eq 0 ]; }; then
    log "FAIL: $by_layer render pass(es) rendered by the layer and ${by_driver:-?} by the driver, expected all by the layer:"
    grep -o '"fallback_reason": *"[^"]*"' "$stats" | sort | uniq -c | head -5 | sed 's/^/    /' || true
    failed=1
  elif [ "$layer_passes" = none ] && [ "$by_layer" -ne 0 ]; then
    log "FAIL: $by_layer render pass(es) rendered by the layer, expected all through the fallback"
    failed=1
  elif [[ "$layer_passes" == at-least:* ]] && [ "$by_layer" -lt "${layer_passes#at-least:}" ]; then
    log "FAIL: $by_layer render pass(es) rendered by the layer, expected at least ${layer_passes#at-least:}"
    grep -o '"fallback_reason": *"[^"]*"' "$stats" | sort | uniq -c | head -5 | sed 's/^/    /' || true
    failed=1
  else
    log "render passes rendered by the layer: $by_layer"
  fi
fi

if [ -n "$one_lsb_if" ] && grep -F "$one_lsb_if" "$layer_log" >/dev/null; then
  log "the layer says '$one_lsb_if': frames may differ by 1 LSB on this host"
  export POM_COMPARE_MAX_DELTA=1
fi

IFS=',' read -r -a frame_list <<<"$frames"
for frame in "${frame_list[@]}"; do
  compare_frame "$image_tool" "frame_$frame" \
    "$work_dir/native/screenshot_frame_$frame.bmp" "$work_dir/layer/screenshot_frame_$frame.bmp" \
    "$work_dir" "$artifact_dir" || failed=1
done

log "timings: native ${native_seconds}s, layer ${layer_seconds}s"
if [ "$failed" -ne 0 ]; then
  keep_logs "$artifact_dir" "$native_log" "$layer_log"
  log "FAILED"
  exit 1
fi
# Images are large: keep only the logs, unless the caller (the demo) wants the frames.
if [ "${POM_KEEP_FRAMES:-0}" != 1 ]; then
  rm -rf "$work_dir/native" "$work_dir/layer" "$work_dir"/*.png
else
  rm -rf "$work_dir/native" "$work_dir/layer"
fi
log "PASSED: ${#frame_list[@]} frame(s) identical"
