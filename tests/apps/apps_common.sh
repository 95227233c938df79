# Shared helpers of the application tests (sourced by run_trace_test.sh,
# run_vkcube_test.sh and xvfb_fixture.sh; not run on its own): messages, the Xvfb
# fixture's state, timed runs under a timeout, checks that the loader really inserted
# the layers asked for, and the native/layer frame comparison.
# shellcheck shell=bash

POM_LOG_TAG="${POM_LOG_TAG:-apps}"

log() { printf '%s: %s\n' "$POM_LOG_TAG" "$*"; }
die() {
  printf '%s: error: %s\n' "$POM_LOG_TAG" "$*" >&2
  exit 2
}

require_command() {
  command -v "$1" >/dev/null 2>&1 || die "'$1' not found on PATH ($2)"
}

# Reads the display the Xvfb fixture started and exports DISPLAY. The fixture's state
# directory is passed explicitly because CTest fixes a test's environment when it is
# configured, before the display number is known.
use_fixture_display() {
  local state_dir="$1"
  { [ -f "$state_dir/display" ] && [ -f "$state_dir/xvfb.pid" ]; } ||
    die "no Xvfb fixture state in $state_dir (run the test through ctest, which starts apps.xvfb.start first, or run xvfb_fixture.sh start --state-dir $state_dir)"
  local pid
  pid="$(cat "$state_dir/xvfb.pid")"
  kill -0 "$pid" 2>/dev/null || die "the fixture's Xvfb (pid $pid) is not running"
  DISPLAY="$(cat "$state_dir/display")"
  export DISPLAY
}

# Vulkan's WSI and several apps insist on an XDG_RUNTIME_DIR that exists with mode 0700.
ensure_runtime_dir() {
  local dir="${XDG_RUNTIME_DIR:-}"
  [ -n "$dir" ] || die "XDG_RUNTIME_DIR is not set (CTest sets it for these tests)"
  mkdir -p "$dir" || die "cannot create XDG_RUNTIME_DIR $dir"
  chmod 0700 "$dir" || die "cannot chmod 0700 XDG_RUNTIME_DIR $dir"
}

# run_timed LABEL TIMEOUT_S LOGFILE CMD...: runs CMD with stdin from /dev/null (it must
# never wait for a terminal) under `timeout`, output to LOGFILE; sets RUN_STATUS and
# RUN_SECONDS. Never exits, so the caller can report and keep artifacts.
# POM_APPS_PRELOAD (set by CMake in sanitizer builds) is preloaded into CMD only: the
# instrumented layers need the ASan runtime loaded first. Leaks of the applications and
# the driver are not ours to report.
run_timed() {
  local label="$1" timeout_s="$2" logfile="$3"
  shift 3
  local preload=()
  if [ -n "${POM_APPS_PRELOAD:-}" ]; then
    preload=(env "LD_PRELOAD=$POM_APPS_PRELOAD" "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0")
  fi
  local start end
  start="$(date +%s.%N)"
  set +e
  timeout --kill-after=10 "$timeout_s" "${preload[@]}" "$@" </dev/null >"$logfile" 2>&1
  RUN_STATUS=$?
  set -e
  end="$(date +%s.%N)"
  RUN_SECONDS="$(awk -v s="$start" -v e="$end" 'BEGIN { printf "%.2f", e - s }')"
  if [ "$RUN_STATUS" -eq 124 ] || [ "$RUN_STATUS" -eq 137 ]; then
    log "$label: TIMED OUT after ${timeout_s}s (log: $logfile)"
  else
    log "$label: exit status $RUN_STATUS in ${RUN_SECONDS}s"
  fi
}

# check_layers_inserted LOGFILE LAYER...: the loader skips a VK_INSTANCE_LAYERS entry
# that fails to load and carries on without it, so a "layer run" could silently be a
# native run. With VK_LOADER_DEBUG=info the loader logs each insertion; require both the
# instance and the device insertion of every layer asked for.
check_layers_inserted() {
  local logfile="$1" layer ok=0
  shift
  for layer in "$@"; do
    if ! grep -qF "Insert instance layer \"$layer\"" "$logfile" ||
      ! grep -qF "Inserted device layer \"$layer\"" "$logfile"; then
      log "FAIL: the loader did not insert $layer (see $logfile):"
      grep -E "failed to load|cannot open shared object|ERROR" "$logfile" | head -5 | sed 's/^/    /' || true
      ok=1
    fi
  done
  return "$ok"
}

# check_no_layer_inserted LOGFILE PATTERN: a native run must not load our layers (e.g.
# through an inherited VK_INSTANCE_LAYERS).
check_no_layer_inserted() {
  local logfile="$1" pattern="$2"
  if grep -E "Insert(ed)? (instance|device) layer \"$pattern" "$logfile" >/dev/null; then
    log "FAIL: the native run loaded a layer matching $pattern (see $logfile)"
    return 1
  fi
}

# Prints the layer under test's own log lines, so a CTest log shows what it said.
show_layer_messages() {
  local logfile="$1" count
  count="$(grep -c '^pomegranate:' "$logfile" || true)"
  [ "$count" -gt 0 ] || return 0
  log "layer messages in $logfile ($count lines, first 20):"
  grep '^pomegranate:' "$logfile" | head -20 | sed 's/^/    /'
}

# compare_frame IMAGE_TOOL NAME IMAGE_A IMAGE_B WORK_DIR ARTIFACT_DIR [LABEL_A LABEL_B]:
# converts both images to alpha-free PNGs and compares them exactly; on a difference,
# keeps the two PNGs and a diff PNG in ARTIFACT_DIR. The labels (default native and
# layer) name the runs in messages and file names. Returns 0 identical, 1 otherwise.
# POM_COMPARE_MAX_DELTA (default 0) is the channel delta compare_frame allows; only a
# documented inherent difference sets it (run_trace_test.sh --one-lsb-if).
compare_frame() {
  local tool="$1" name="$2" image_a="$3" image_b="$4" work_dir="$5" artifact_dir="$6"
  local label_a="${7:-native}" label_b="${8:-layer}"
  local png_a="$work_dir/${name}_${label_a}.png" png_b="$work_dir/${name}_${label_b}.png"
  local diff_png="$work_dir/${name}_diff.png" missing=0 verdict status
  [ -f "$image_a" ] || { log "$name: FAIL: $label_a run produced no image $image_a"; missing=1; }
  [ -f "$image_b" ] || { log "$name: FAIL: $label_b run produced no image $image_b"; missing=1; }
  [ "$missing" -eq 0 ] || return 1
  "$tool" convert "$image_a" "$png_a" || { log "$name: FAIL: cannot convert $image_a"; return 1; }
  "$tool" convert "$image_b" "$png_b" || { log "$name: FAIL: cannot convert $image_b"; return 1; }
  rm -f "$diff_png"
  set +e
  verdict="$("$tool" compare "$png_a" "$png_b" "$diff_png" "${POM_COMPARE_MAX_DELTA:-0}")"
  status=$?
  set -e
  if [ "$status" -eq 0 ]; then
    log "$name: $verdict"
    return 0
  fi
  log "$name: FAIL ($label_a vs $label_b): $verdict"
  mkdir -p "$artifact_dir"
  cp "$png_a" "$png_b" "$artifact_dir/"
  [ -f "$diff_png" ] && cp "$diff_png" "$artifact_dir/"
  log "$name: kept $label_a/$label_b/diff PNGs in $artifact_dir"
  return 1
}

# keep_logs ARTIFACT_DIR LOG...: copies run logs next to the failing frames.
keep_logs() {
  local artifact_dir="$1"
  shift
  mkdir -p "$artifact_dir"
  local logfile
  for logfile in "$@"; do
    [ -f "$logfile" ] && cp "$logfile" "$artifact_dir/"
  done
  log "logs kept in $artifact_dir"
}
