#!/usr/bin/env bash
# The main demo: installs what is missing, builds, and runs real applications natively
# and through the layer, side by side (`pomegranate compare`): the layer in its default
# mode (pomegranate: render passes on the machine, the others through the driver,
# logged) under three gfxreconstruct traces of real programs that the repository holds
# (tests/data/traces: vkcube, a textured Sascha Willems sample, vkmark's six scenes); the
# frames of both runs land in out/demo/ and the summary says whether they are identical. Then the paper's three scenes
# (samples/: March, Nurbs, Tex3D) natively and on the Pomegranate model at n = 4, 16, 64,
# with statistics, and tools/report turns them into out/report.html (the paper's tables,
# plots, a scalability model, pixel comparisons).
#   BUILD_DIR=build   where to build (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
build_dir="${BUILD_DIR:-build}"
out="$root/out/demo"

# One line per step with its number and the time since the start.
steps_total=13
steps_done=0
step() {
  steps_done=$((steps_done + 1))
  printf '\ndemo: [%d/%d %02d:%02d] %s\n' "$steps_done" "$steps_total" $((SECONDS / 60)) $((SECONDS % 60)) "$*"
}

step "installing missing packages"
bash scripts/install-deps.sh
step "building into $build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build_dir" -j "$(nproc)" --target VkLayer_pomegranate pomegranate_command \
  pom_sample_march pom_sample_nurbs pom_sample_tex3d
pomegranate="$root/$build_dir/bin/pomegranate"
traces_dir="$root/tests/data/traces"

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
DISPLAY="$(cat "$out/xvfb/display")"
export DISPLAY
for trace in vkcube_50f sw_texture vkmark_6scenes; do
  step "replaying $trace natively and through the layer (frames ${frames[$trace]})"
  set +e
  "$pomegranate" compare --frames "${frames[$trace]}" --timeout 300 --out "$out/$trace" \
    "$traces_dir/$trace.gfxr" 2>&1 | tee "$out/$trace.log" | sed -u 's/^pomegranate: */  /'
  status="${PIPESTATUS[0]}"
  set -e
  case "$status" in
    0) summary+=("  $trace: frames ${frames[$trace]} identical to native lavapipe") ;;
    1) summary+=("  $trace: DIFFERENT from native (see $out/$trace.log and $out/$trace/difference)") ;;
    *) summary+=("  $trace: the comparison failed (exit status $status, see $out/$trace.log)") ;;
  esac
done

# The samples: natively, then through the layer in pomegranate mode at each n. The sizes
# are the samples' defaults (256 x 256; March 64^3 volume, Nurbs 128 patches x 4 passes,
# Tex3D 64 slices), except Tex3D's frame, 512 x 512: at 256 x 256 each slice is cut into
# 32 stamp pieces, so at n = 64 round robin gives every rasterizer the same stamp slice
# after slice and the balance says more about that than about the architecture. About
# two minutes for all nine layer runs on two cores.
samples_out="$out/samples"
mkdir -p "$samples_out"
notes="$samples_out/notes.txt"
: >"$notes"
layer_env=(VK_ADD_LAYER_PATH="$root/$build_dir/icd_json" VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere
           POMEGRANATE_MODE=pomegranate)
declare -A sample_args=([march]="" [nurbs]="" [tex3d]="--width 512 --height 512")
run_sample() {  # run_sample <sample> <basename> [VAR=value...]: one run, PNG + stdout log (+ stats)
  local sample="$1" base="$2"
  shift 2
  local start=$SECONDS
  # shellcheck disable=SC2086  # the sample's arguments are words
  if env "$@" timeout 900 "$build_dir/samples/pom_sample_$sample" ${sample_args[$sample]} --out "$samples_out/$base.png" \
      >"$samples_out/$base.log" 2>&1; then
    printf '  %-34s %3ds\n' "$base" $((SECONDS - start))
  else
    printf '  %-34s FAILED after %ds (see %s)\n' "$base" $((SECONDS - start)) "$samples_out/$base.log"
    echo "$base: the run failed (exit status), see its log" >>"$notes"
  fi
  grep -h "pomegranate: \(error\|warn\)" "$samples_out/$base.log" | sort -u | head -3 | sed 's/^/    /' || true
}
samples_start=$SECONDS
for sample in march nurbs tex3d; do
  step "sample $sample: natively, then on the Pomegranate model at n = 4, 16, 64"
  run_sample "$sample" "$sample-native"
  for n in 4 16 64; do
    run_sample "$sample" "$sample-n$n" "${layer_env[@]}" POMEGRANATE_PIPELINES=$n \
      POMEGRANATE_STATS="$samples_out/$sample-n$n.json"
  done
done

# Comparison architectures (paper 5.4), when this layer build has POMEGRANATE_ARCH: an
# invalid value makes the layer log the valid ones.
step "comparison architectures (POMEGRANATE_ARCH)"
probe="$(env "${layer_env[@]}" POMEGRANATE_ARCH=not-an-architecture POMEGRANATE_PIPELINES=2 \
  "$build_dir/samples/pom_sample_march" --volume 12 --width 16 --height 16 --out "$samples_out/probe.png" 2>&1 || true)"
rm -f "$samples_out/probe.png"
archs="$(printf '%s\n' "$probe" | sed -n "s/.*POMEGRANATE_ARCH='not-an-architecture' is invalid (expected \([^)]*\)).*/\1/p" |
  head -1 | tr -d ' ' | tr '|' ' ')"
if [ -n "$archs" ]; then
  for arch in $archs; do
    [ "$arch" = pomegranate ] && continue
    run_sample march "march-n64-$arch" "${layer_env[@]}" POMEGRANATE_PIPELINES=64 POMEGRANATE_ARCH="$arch" \
      POMEGRANATE_STATS="$samples_out/march-n64-$arch.json"
  done
else
  echo "  this layer build has no POMEGRANATE_ARCH setting: comparison architectures not run"
  echo "POMEGRANATE_ARCH is not supported by this layer build (an invalid value is not reported), so the comparison architectures were not run." >>"$notes"
fi

# The visualisation (POMEGRANATE_VIS tints pixels by unit), kept if it changes the image.
step "visualisation (POMEGRANATE_VIS=rasterizer, March at n = 16)"
run_sample march march-vis-rasterizer "${layer_env[@]}" POMEGRANATE_PIPELINES=16 POMEGRANATE_VIS=rasterizer
if cmp -s "$samples_out/march-vis-rasterizer.png" "$samples_out/march-native.png"; then
  rm -f "$samples_out/march-vis-rasterizer.png"
  echo "  POMEGRANATE_VIS had no effect (not implemented in this build)"
  echo "POMEGRANATE_VIS=rasterizer left the image unchanged in this build, so no visualisation is shown." >>"$notes"
fi
samples_seconds=$((SECONDS - samples_start))
echo "The samples ran at 256 x 256 (Tex3D at 512 x 512) in ${samples_seconds}s in all." >>"$notes"

step "report"
python3 tools/report/report.py --dir "$samples_out" --out "$root/out/report.html" --notes "$notes" \
  | tee "$samples_out/report-summary.txt"

step "summary (traces in mode: ${POMEGRANATE_MODE:-pomegranate}; samples in pomegranate mode)"
printf '%s\n' "${summary[@]}"
sed -n 's/^report: *//p' "$samples_out/report-summary.txt" | grep -v '^wrote' | sed 's/^/  samples: /'
echo "demo: samples took ${samples_seconds}s; trace frames are under $out/, sample images and statistics under $samples_out/"
echo "demo: report: $root/out/report.html"
