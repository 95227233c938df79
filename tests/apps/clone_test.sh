#!/usr/bin/env bash
# A clone runs alone: clones the source repository's committed HEAD into an empty
# temporary folder (nothing beside it: no ../shared), configures it, and requires that
# the configuration finds the demo's traces in the clone (tests/data/traces), registers
# their tests and says in one line which shared traces it skipped; then replays the
# demo's first trace from the clone natively and through the layer (`pomegranate
# compare`, frames as the demo takes them) and renders one sample natively and through
# the layer, both identical. The programs are this build's (building the clone again
# would take minutes on two cores; CI builds from a clean clone anyway), the data and the
# configuration are the clone's.
#
#   clone_test.sh --source DIR --launcher PATH --sample PATH --image-tool PATH --work-dir DIR
set -euo pipefail

POM_LOG_TAG="clone_test"
# shellcheck source=apps_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/apps_common.sh"

source_dir="" launcher="" sample="" image_tool="" work_dir=""
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option $1 needs a value"
  case "$1" in
    --source) source_dir="$2" ;;
    --launcher) launcher="$2" ;;
    --sample) sample="$2" ;;
    --image-tool) image_tool="$2" ;;
    --work-dir) work_dir="$2" ;;
    *) die "unknown option $1" ;;
  esac
  shift 2
done
for required in source_dir launcher sample image_tool work_dir; do
  [ -n "${!required}" ] || die "--${required//_/-} is required"
done
require_command git "Debian package git"
if ! git -C "$source_dir" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  log "skipped: $source_dir is not a git work tree (a source archive), so there is nothing to clone"
  exit 77
fi

rm -rf "$work_dir"
mkdir -p "$work_dir"
empty="$(mktemp -d "${TMPDIR:-/tmp}/pom-clone-XXXXXX")"
trap 'rm -rf "$empty"' EXIT
clone="$empty/pomegranate-vk"
git clone --quiet --no-hardlinks "$source_dir" "$clone"
log "cloned $(git -C "$clone" rev-parse --short HEAD) into $clone (uncommitted changes of $source_dir are not in it)"
[ ! -e "$empty/shared" ] || die "$empty/shared exists: the clone is not alone"
[ "$(ls -A "$empty")" = "pomegranate-vk" ] || die "$empty holds more than the clone"

failed=0
# Configure only; POMEGRANATE_TRACES_DIR left to its default, <clone>/../shared/traces.
if ! cmake -S "$clone" -B "$clone/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$work_dir/configure.log" 2>&1; then
  log "FAIL: the clone does not configure:"
  tail -20 "$work_dir/configure.log" | sed 's/^/    /'
  exit 1
fi
skipped="$(grep -c "traces skipped, no shared trace set" "$work_dir/configure.log" || true)"
if [ "$skipped" -ne 1 ]; then
  log "FAIL: the configuration did not say once which shared traces it skipped ($skipped lines)"
  failed=1
else
  log "configure says: $(grep "traces skipped" "$work_dir/configure.log" | sed 's/^-- //')"
fi
(cd "$clone/build" && ctest -N) >"$work_dir/tests.txt"
for test_name in apps.pomegranate.trace.vkcube_50f apps.pomegranate.trace.sw_texture apps.pomegranate.trace.vkmark_6scenes \
    apps.trace.vkcube_50f apps.trace.skipped; do
  grep -qE "Test +#[0-9]+: $test_name\$" "$work_dir/tests.txt" || { log "FAIL: the clone has no test $test_name"; failed=1; }
done
if grep -qE "apps\.(pomegranate\.)?trace\.sw_triangle_30f\$" "$work_dir/tests.txt"; then
  log "FAIL: a shared trace's test was registered although the clone has no shared trace set"
  failed=1
fi

# The demo's first trace, from the clone (run_timed: in a sanitizer build the programs
# get ASan's runtime preloaded, as the instrumented layer needs).
run_timed "pomegranate compare" 300 "$work_dir/compare.log" "$launcher" compare --frames 1,25,50 --timeout 300 \
  --out "$work_dir/trace" "$clone/tests/data/traces/vkcube_50f.gfxr"
sed 's/^/    /' "$work_dir/compare.log"
[ "$RUN_STATUS" -eq 0 ] || { log "FAIL: pomegranate compare on the clone's vkcube_50f exited with $RUN_STATUS"; failed=1; }

# One sample, natively and through the layer.
layer_dir="$(dirname "$(dirname "$launcher")")/icd_json"
run_timed "march native" 300 "$work_dir/march-native.log" "$sample" --volume 16 --width 96 --height 80 \
  --out "$work_dir/march-native.png"
[ "$RUN_STATUS" -eq 0 ] || failed=1
run_timed "march layer" 300 "$work_dir/march-layer.log" env VK_ADD_LAYER_PATH="$layer_dir" \
  VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere POMEGRANATE_PIPELINES=4 \
  POMEGRANATE_STATS="$work_dir/march.json" \
  "$sample" --volume 16 --width 96 --height 80 --out "$work_dir/march-layer.png"
[ "$RUN_STATUS" -eq 0 ] || failed=1
if [ "$failed" -eq 0 ]; then
  if "$image_tool" compare "$work_dir/march-native.png" "$work_dir/march-layer.png" "$work_dir/march-diff.png"; then
    grep -q '"rendered_by_layer": *[1-9]' "$work_dir/march.json" ||
      { log "FAIL: the sample's passes did not reach the machine"; failed=1; }
  else
    failed=1
  fi
fi

if [ "$failed" -ne 0 ]; then
  log "FAILED (logs in $work_dir)"
  exit 1
fi
log "PASSED: a clone with nothing beside it configures, finds its traces and renders them identically"
