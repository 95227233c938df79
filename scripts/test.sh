#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (unit, layer behaviour, image
# scenes, real applications). Usage: scripts/test.sh [extra ctest arguments]
#   BUILD_DIR=build      where to build (default: build)
#   POMEGRANATE_SANITIZE=ON   build with AddressSanitizer + UBSan (in BUILD_DIR, default build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

sanitize="${POMEGRANATE_SANITIZE:-OFF}"
default_dir=build
[ "$sanitize" = "ON" ] && default_dir=build-asan
build_dir="${BUILD_DIR:-$default_dir}"
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
jobs="$(nproc)"

echo "test: configuring $build_dir (sanitize=$sanitize, werror=$werror)"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPOMEGRANATE_WERROR="$werror" -DPOMEGRANATE_SANITIZE="$sanitize" >/dev/null
echo "test: building with $jobs jobs"
cmake --build "$build_dir" -j "$jobs"

if [ "$sanitize" = "ON" ]; then
  # The layer is a shared object loaded into test processes that are themselves built
  # with ASan; leaks in the Vulkan driver and loader are not ours to report.
  export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi
echo "test: running ctest"
cd "$build_dir"
ctest --output-on-failure -j "$jobs" "$@"
