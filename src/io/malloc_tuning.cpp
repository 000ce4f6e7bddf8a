#include "io/malloc_tuning.hpp"

#include <malloc.h>

namespace fg {

namespace {
// glibc rejects an mmap threshold above HEAP_MAX_SIZE / 2, which is 32 MiB on 64-bit.
constexpr int kMmapThreshold = 32 * 1024 * 1024;
// Keep up to 1 GiB of freed heap: a frame's buffers are needed again for the next frame.
constexpr int kTrimThreshold = 1024 * 1024 * 1024;
}  // namespace

bool tune_malloc_for_large_frames() {
    // Setting either also turns off glibc's dynamic threshold adjustment, which is the point.
    const bool mmap_ok = ::mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
    const bool trim_ok = ::mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
    return mmap_ok && trim_ok;
}

}  // namespace fg
