#!/usr/bin/env bash
# The random-scene fuzzer over any range of seeds and pipeline counts (tests/fuzz):
#   scripts/fuzz.sh --seeds A..B [--pipelines 1,4,64] [--include-open] [--build DIR]
# Every seed's scene is rendered natively and through the layer (pomegranate mode) in one
# process and compared bit for bit; a differing scene is reduced and printed with its
# seed. Prints a summary per pipeline count (exact seeds, passes on the machine, fallbacks
# and their reasons) and exits 1 if any seed differed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build"
seeds=""
pipelines="1,4,64"
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --pipelines) pipelines="$2"; shift 2 ;;
    --include-open) extra+=(--include-open); shift ;;
    --build) build="$2"; shift 2 ;;
    *) echo "usage: $0 --seeds A..B [--pipelines 1,4,64] [--include-open] [--build DIR]" >&2; exit 2 ;;
  esac
done
if [[ -z "$seeds" ]]; then
  echo "usage: $0 --seeds A..B [--pipelines 1,4,64] [--include-open] [--build DIR]" >&2
  exit 2
fi
fuzz="$build/tests/fuzz/pom_fuzz"
if [[ ! -x "$fuzz" ]]; then
  echo "fuzz: $fuzz not built (cmake --build $build --target pom_fuzz)" >&2
  exit 2
fi
export VK_ADD_LAYER_PATH="$build/icd_json"
status=0
IFS=',' read -ra counts <<< "$pipelines"
for n in "${counts[@]}"; do
  echo "== n = $n, seeds $seeds"
  POMEGRANATE_MODE=pomegranate POMEGRANATE_PIPELINES="$n" POMEGRANATE_LOG=error \
    "$fuzz" --seeds "$seeds" "${extra[@]}" || status=1
done
exit $status
