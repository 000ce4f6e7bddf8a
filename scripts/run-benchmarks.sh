#!/bin/sh
# Runs every benchmark program the build produced: BUILD_DIR/bin/*_bench.
# Usage: scripts/run-benchmarks.sh BUILD_DIR [extra Google Benchmark flags...]
# The machine should be otherwise idle: results are wall-clock times.
set -eu

if [ $# -lt 1 ]; then
    echo "usage: $0 BUILD_DIR [benchmark flags...]" >&2
    exit 64
fi
build_dir=$1
shift

if [ ! -d "$build_dir/bin" ]; then
    echo "run-benchmarks: $build_dir/bin does not exist: build first (make build)" >&2
    exit 66
fi

found=0
status=0
for bench in "$build_dir"/bin/*_bench; do
    [ -x "$bench" ] || continue
    found=1
    echo "== $(basename "$bench")"
    "$bench" "$@" || status=1
done

if [ "$found" = 0 ]; then
    echo "run-benchmarks: no *_bench programs in $build_dir/bin" >&2
    exit 66
fi
exit "$status"
