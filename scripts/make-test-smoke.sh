#!/bin/sh
# Regenerates assets/test_smoke.jxl, the image `firegimbal --demo` writes:
# the simulated scene (sim/scene_renderer.hpp, default parameters) looking at
# the smoke plume, 1280x1024 RGB, JPEG XL distance 1.0, effort 7, upright.
# Usage: scripts/make-test-smoke.sh [BUILD_DIR]   (default: build)
# The same libjxl version gives the same bytes; docs/demo-and-display.md.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
cmake -S "$root" -B "$build" >/dev/null
cmake --build "$build" --target make_test_smoke -j2
"$build/bin/make_test_smoke" "$root/assets/test_smoke.jxl" \
    --width 1280 --height 1024 --distance 1.0 --effort 7
