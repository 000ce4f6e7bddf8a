#pragma once
// Minimum and warm-up times of the benchmarks that set their own. Under the smoke pass
// of `make test` (FG_BENCH_SMOKE set, bench/CMakeLists.txt) each benchmark runs about
// once: it proves the benchmark still runs, and measures nothing.

#include <cstdlib>

namespace fg {

inline double bench_seconds(double seconds) {
    return std::getenv("FG_BENCH_SMOKE") != nullptr ? 1e-6 : seconds;
}

}  // namespace fg
