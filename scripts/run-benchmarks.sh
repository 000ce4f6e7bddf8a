#!/bin/sh
# `make bench`: the bench table first (fg-bench-table: build/bench/bench-table.md and .json,
# docs/performance.md "The bench table"), then every benchmark program the build produced
# (BUILD_DIR/bin/*_bench), each also writing its results as JSON to BUILD_DIR/bench/.
# Usage: scripts/run-benchmarks.sh BUILD_DIR [extra Google Benchmark flags...]
# BENCH_QUICK=1: the table's short mode (about 3 minutes instead of 5).
# A missed goal is a measurement, not a failure: the exit status is non-zero only when a
# program could not run (a harness error). The machine should be otherwise idle: the table
# prints its load average at the start and the end.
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
out="$build_dir/bench"
mkdir -p "$out"

status=0
if [ -x "$build_dir/bin/fg-bench-table" ]; then
    echo "== fg-bench-table"
    if [ "${BENCH_QUICK:-0}" = 1 ]; then quick=--quick; else quick=; fi
    "$build_dir/bin/fg-bench-table" --out "$out" $quick || status=1
else
    echo "run-benchmarks: $build_dir/bin/fg-bench-table missing: build first (make build)" >&2
    status=1
fi

found=0
for bench in "$build_dir"/bin/*_bench; do
    [ -x "$bench" ] || continue
    found=1
    name=$(basename "$bench")
    echo "== $name"
    "$bench" --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@" || status=1
done

if [ "$found" = 0 ]; then
    echo "run-benchmarks: no *_bench programs in $build_dir/bin" >&2
    exit 66
fi
if [ -f "$out/bench-table.md" ]; then
    echo "== the bench table ($out/bench-table.md, .json)"
    cat "$out/bench-table.md"
fi
exit "$status"
