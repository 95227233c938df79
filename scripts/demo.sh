#!/usr/bin/env bash
# The main demo: installs what is missing, builds, and runs real applications natively
# and through the layer, side by side. Today that is the capture-and-replay layer
# under three gfxreconstruct traces of real programs (vkcube, a textured Sascha Willems
# sample, vkmark's six scenes); the frames of both runs land in out/demo/ and the
# summary says whether they are identical.
#   BUILD_DIR=build   where to build (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
build_dir="${BUILD_DIR:-build}"
out="$root/out/demo"

step() { printf '\ndemo: %s\n' "$*"; }

step "installing missing packages"
bash scripts/install-deps.sh
step "building into $build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build_dir" -j "$(nproc)" --target VkLayer_pomegranate pom_apps_test_deps

traces_dir="$(sed -n 's/^POMEGRANATE_TRACES_DIR:[A-Z]*=//p' "$build_dir/CMakeCache.txt")"
[ -d "$traces_dir" ] || { echo "demo: error: traces not found in '$traces_dir' (configure with -DPOMEGRANATE_TRACES_DIR=...)" >&2; exit 1; }

step "the layer as the Vulkan loader sees it"
VK_ADD_LAYER_PATH="$root/$build_dir/icd_json" VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere \
  vulkaninfo --summary 2>/dev/null | grep -E "VK_LAYER_POMEGRANATE|deviceName" | sed 's/^/  /'

rm -rf "$out"
mkdir -p "$out"
export XDG_RUNTIME_DIR="$out/xdg-runtime"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 0700 "$XDG_RUNTIME_DIR"
export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
bash tests/apps/xvfb_fixture.sh start --state-dir "$out/xvfb" >/dev/null
trap 'bash tests/apps/xvfb_fixture.sh stop --state-dir "$out/xvfb" >/dev/null 2>&1 || true' EXIT

declare -A frames=([vkcube_50f]=1,25,50 [sw_texture]=1,10,20 [vkmark_6scenes]=1,60,100,125,150,200)
summary=()
for trace in vkcube_50f sw_texture vkmark_6scenes; do
  step "replaying $trace natively and through the layer (frames ${frames[$trace]})"
  if POM_KEEP_FRAMES=1 bash tests/apps/run_trace_test.sh --trace "$traces_dir/$trace.gfxr" --frames "${frames[$trace]}" \
      --layers VK_LAYER_POMEGRANATE_sort_everywhere --layer-path "$root/$build_dir/icd_json" \
      --image-tool "$root/$build_dir/tests/apps/pom_image_compare" --xvfb-state "$out/xvfb" \
      --work-dir "$out/$trace" --artifact-dir "$out/$trace/differences" --timeout 300 >"$out/$trace.log" 2>&1; then
    summary+=("  $trace: frames ${frames[$trace]} identical to native lavapipe")
  else
    summary+=("  $trace: DIFFERENT from native (see $out/$trace.log and $out/$trace/differences)")
  fi
  grep -E "identical|differ|FAIL" "$out/$trace.log" | sed 's/^/  /' | head -10 || true
done

step "summary (mode: ${POMEGRANATE_MODE:-capture})"
printf '%s\n' "${summary[@]}"
echo "demo: frames (native and layer PNGs) are under $out/"
