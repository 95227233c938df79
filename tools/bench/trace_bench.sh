#!/usr/bin/env bash
# The trace benchmark (issue "end to end", benchmark; not a test): replays each
# gfxreconstruct trace (the repository's tests/data/traces, and the shared set in
# ../shared/traces or $POMEGRANATE_TRACES_DIR when it is there) natively and through the layer in pomegranate
# mode for several pipeline counts, in the same run, and prints the median frame time of
# the runs after a warm-up and the ratio layer / native. Frame time is gfxrecon-replay's
# own measurement over frames [2, last] (--measurement-frame-range, GPU work flushed at
# both ends), divided by the frames measured.
#
#   tools/bench/trace_bench.sh [--runs N] [--pipelines 1,4,16] [--traces a,b,...] [--build DIR]
#     --runs N        measured runs per configuration after one warm-up (default 10)
#     --pipelines L   POMEGRANATE_PIPELINES values (default 1,4,16)
#     --traces L      trace names without .gfxr (default: every trace)
#     --build DIR     the build tree with the layer (default build)
# Runs everything on one Xvfb (xvfb-run). Run it on an otherwise idle machine.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
runs=10 pipelines="1,4,16" traces="" build_dir="build"
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || { echo "trace_bench: option $1 needs a value" >&2; exit 2; }
  case "$1" in
    --runs) runs="$2" ;;
    --pipelines) pipelines="$2" ;;
    --traces) traces="$2" ;;
    --build) build_dir="$2" ;;
    *) echo "trace_bench: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "trace_bench: --runs takes a positive number" >&2; exit 2; }
bundled_dir="$root/tests/data/traces"
shared_dir="${POMEGRANATE_TRACES_DIR:-$root/../shared/traces}"
layer_path="$root/$build_dir/icd_json"
[ -d "$layer_path" ] || { echo "trace_bench: no layer manifest in $layer_path (build first)" >&2; exit 2; }
command -v gfxrecon-replay >/dev/null || { echo "trace_bench: gfxrecon-replay missing (package gfxreconstruct)" >&2; exit 2; }
if [ -z "${DISPLAY:-}" ]; then
  # One virtual display for the whole benchmark, larger than every trace's window:
  # gfxrecon-replay 0.9.18 waits forever for a window manager when a window fills the
  # screen (tests/apps/xvfb_fixture.sh).
  exec xvfb-run -a -s "-screen 0 1920x1080x24" "$0" --runs "$runs" --pipelines "$pipelines" --traces "$traces" \
    --build "$build_dir"
fi
export VK_ICD_FILENAMES="${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# One replay; prints milliseconds per measured frame, or "fail".
replay_ms() {  # replay_ms <trace file> [VAR=value...]
  local trace="$1"
  shift
  local out
  if ! out="$(cd "$work" && env "$@" timeout 600 gfxrecon-replay --measurement-frame-range 2-1000000 \
      --flush-measurement-range "$trace" 2>&1)"; then
    echo fail
    return
  fi
  printf '%s\n' "$out" | sed -n 's/.*FPS: [0-9.]* fps, \([0-9.]*\) seconds, \([0-9]*\) frames.*/\1 \2/p' |
    awk '{ if ($2 > 0) printf "%.3f\n", 1000 * $1 / $2; else print "fail" }' | tail -1
}

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "fail"; else if (NR % 2) print v[(NR + 1) / 2]; else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

IFS=',' read -r -a ns <<<"$pipelines"
if [ -n "$traces" ]; then IFS=',' read -r -a names <<<"$traces"; else
  names=()
  for f in "$bundled_dir"/*.gfxr "$shared_dir"/*.gfxr; do
    [ -e "$f" ] || continue
    name="$(basename "$f" .gfxr)"
    [[ " ${names[*]} " == *" $name "* ]] || names+=("$name")
  done
  [ -d "$shared_dir" ] || echo "trace_bench: no shared trace set at $shared_dir: the repository's ${#names[@]} traces only"
fi
header="$(printf '%-22s %12s' trace "native ms")"
for n in "${ns[@]}"; do header+="$(printf ' %20s' "n=$n ms (x native)")"; done
echo "trace_bench: median frame time of $runs runs after a warm-up; layer in pomegranate mode;"
echo "trace_bench: the configurations of a trace take turns run by run, so a change in machine load"
echo "trace_bench: during the measurement reaches all of them alike"
echo "$header"
layer_env=(VK_ADD_LAYER_PATH="$layer_path" VK_INSTANCE_LAYERS=VK_LAYER_POMEGRANATE_sort_everywhere POMEGRANATE_MODE=pomegranate)
for name in "${names[@]}"; do
  trace="$bundled_dir/$name.gfxr"
  [ -r "$trace" ] || trace="$shared_dir/$name.gfxr"
  [ -r "$trace" ] || { printf '%-22s %s
' "$name" "no such trace"; continue; }
  # Configuration 0 is native, configuration k the layer at n = ns[k-1].
  configs=("native")
  for n in "${ns[@]}"; do configs+=("$n"); done
  declare -A samples=() failed=()
  run_config() {  # run_config <config>: one replay, appended to samples
    local v
    if [ "$1" = native ]; then v="$(replay_ms "$trace")"
    else v="$(replay_ms "$trace" "${layer_env[@]}" POMEGRANATE_PIPELINES="$1")"; fi
    if [ "$v" = fail ]; then failed[$1]=1; else samples[$1]+="$v "; fi
  }
  for c in "${configs[@]}"; do run_config "$c"; samples[$c]=""; done  # warm-up
  for ((i = 0; i < runs; ++i)); do
    for c in "${configs[@]}"; do [ -n "${failed[$c]:-}" ] || run_config "$c"; done
  done
  result() {  # result <config>: the median, or fail
    if [ -n "${failed[$1]:-}" ]; then echo fail; else printf '%s\n' ${samples[$1]} | median; fi
  }
  native="$(result native)"
  line="$(printf '%-22s %12s' "$name" "$native")"
  for n in "${ns[@]}"; do
    layer="$(result "$n")"
    if [ "$native" = fail ] || [ "$layer" = fail ]; then
      line+="$(printf ' %20s' "$layer")"
    else
      line+="$(printf ' %20s' "$layer ($(awk -v a="$layer" -v b="$native" 'BEGIN { printf "%.1fx", a / b }'))")"
    fi
  done
  echo "$line"
  unset samples failed
done
