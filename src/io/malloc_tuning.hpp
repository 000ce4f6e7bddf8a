#pragma once
// glibc malloc settings for the encoder's large short-lived buffers (DESIGN.md part 4).
//
// libjxl allocates 200-450 MB of temporary buffers per 5 MP frame. With glibc's defaults the
// big blocks are mmap()ed and unmapped on every frame, so every frame page-faults all of them
// again; keeping them in the heap cut single-frame encode time by 25-35 % (docs/encoding.md).

namespace fg {

/// Raises M_MMAP_THRESHOLD (to its maximum, 32 MiB on 64-bit) and M_TRIM_THRESHOLD (1 GiB) so
/// freed encoder buffers are reused instead of returned to the kernel. Call once at start-up,
/// before threads start. Returns false when glibc refused a setting (the defaults then stay).
bool tune_malloc_for_large_frames();

}  // namespace fg
