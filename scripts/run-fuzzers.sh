#!/bin/sh
# Runs every libFuzzer target in BUILD_DIR/bin (or only the NAMEs given) for SECONDS each,
# on a temporary copy of its seed corpus fuzz/corpus/<name without _fuzz>/ (the repository
# is never written to). Prints one summary line per fuzzer; exits non-zero if any fuzzer
# crashed or failed. The fuzz build's ctest runs it once per fuzzer (fuzz/CMakeLists.txt).
# Usage: scripts/run-fuzzers.sh BUILD_DIR SECONDS [NAME...]
set -u

usage() {
    echo "usage: $0 BUILD_DIR SECONDS [NAME...]  (SECONDS: a whole number >= 1;" \
        "NAME: a fuzzer in BUILD_DIR/bin, e.g. telemetry_codec_fuzz)" >&2
    exit 64
}

[ $# -ge 2 ] || usage
build_dir=$1
seconds=$2
shift 2
case $seconds in
    '' | *[!0-9]*) usage ;;
esac
[ "$seconds" -ge 1 ] || usage

repo=$(cd "$(dirname "$0")/.." && pwd)
failed=0
found=0

# One fuzzer: prints its summary line, returns non-zero on a crash.
run_one() {
    fuzzer=$1
    name=$(basename "$fuzzer")
    seeds="$repo/fuzz/corpus/${name%_fuzz}"
    work=$(mktemp -d "${TMPDIR:-/tmp}/fg-fuzz-$name.XXXXXX") || return 1
    mkdir "$work/corpus"
    if [ -d "$seeds" ]; then
        cp "$seeds"/* "$work/corpus/" 2>/dev/null
    else
        echo "$name: warning: no seed corpus at $seeds" >&2
    fi
    seeded=$(find "$work/corpus" -type f | wc -l)
    "$fuzzer" -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/" \
        "$work/corpus" >"$work/log" 2>&1
    rc=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -n 1)
    grown=$(find "$work/corpus" -type f | wc -l)
    if [ "$rc" -eq 0 ]; then
        echo "$name: ok, ${runs:-?} runs in ${seconds}s, corpus $seeded -> $grown inputs"
        rm -rf "$work"
        return 0
    fi
    artifacts=
    for a in "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* "$work"/slow-unit-*; do
        [ -e "$a" ] && artifacts="$artifacts $(basename "$a")"
    done
    echo "$name: FAILED (exit $rc) after ${runs:-?} runs; artifacts: ${artifacts:-none};" \
        "log and inputs kept in $work"
    grep -m 1 -E 'ERROR|invariant broken' "$work/log" | sed "s/^/$name:   /"
    return 1
}

if [ $# -gt 0 ]; then
    for name in "$@"; do
        fuzzer="$build_dir/bin/$name"
        if [ ! -x "$fuzzer" ]; then
            echo "$name: no such fuzzer: $fuzzer is not an executable" >&2
            failed=$((failed + 1))
            continue
        fi
        found=$((found + 1))
        run_one "$fuzzer" || failed=$((failed + 1))
    done
else
    for fuzzer in "$build_dir"/bin/*_fuzz; do
        [ -x "$fuzzer" ] || continue
        found=$((found + 1))
        run_one "$fuzzer" || failed=$((failed + 1))
    done
fi

if [ "$found" -eq 0 ] && [ "$failed" -eq 0 ]; then
    echo "no fuzz targets (*_fuzz) in $build_dir/bin: build them first (make fuzz)" >&2
    exit 1
fi
echo "fuzzers: $found run, $failed failed"
[ "$failed" -eq 0 ]
