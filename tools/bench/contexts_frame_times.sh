#!/usr/bin/env bash
# Frame time of the multi-threaded samples (--contexts N) versus the single-threaded ones,
# through the Pomegranate layer (not a test). For March and Nurbs: the serial frame
# (contexts 1, one command buffer) and N = 2, 4, 8 contexts recorded by N threads and
# submitted together with VK_POMEGRANATE_parallel_api, each at POMEGRANATE_PIPELINES=n in
# pomegranate mode; the table gives the median submit-to-fence frame time and the time the
# threads took to record the frame (once). The contexts are totally ordered (a semaphore
# chain, samples/common/sample_runner.h) and merged into one pass that one geometry stage
# runs, so no speed-up is expected from the frame time: the column shows the cost of the
# resolution, scheduling and merge.
#
# usage: tools/bench/contexts_frame_times.sh [build-dir] [frames] [pipelines]
set -euo pipefail
build=${1:-build}
frames=${2:-3}
pipelines=${3:-4}
export VK_ICD_FILENAMES=${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
export VK_ADD_LAYER_PATH=$build/icd_json
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
declare -A args=(
  [march]="--width 128 --height 128 --volume 36"
  [nurbs]="--width 128 --height 128 --ring 12 --tube 6 --tess 6 --passes 2"
)
printf 'pomegranate mode, n = %s, %s frames (median), %s\n' "$pipelines" "$frames" "$(nproc) cores"
printf '%-7s %-9s %12s %12s\n' sample contexts "frame ms" "record ms"
for sample in march nurbs; do
  for contexts in 1 2 4 8; do
    extra=()
    [ "$contexts" -gt 1 ] && extra=(--contexts "$contexts")
    report=$(VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere POMEGRANATE_MODE=pomegranate \
      POMEGRANATE_PIPELINES=$pipelines "$build/samples/pom_sample_$sample" ${args[$sample]} \
      --frames "$frames" --out "$out/$sample-$contexts.png" "${extra[@]}")
    frame=$(awk '$1 == "frame" {print $2}' <<<"$report")
    record=$(awk '$1 == "record" {print $2}' <<<"$report")
    printf '%-7s %-9s %12s %12s\n' "$sample" "$contexts" "$frame" "${record:--}"
  done
done
