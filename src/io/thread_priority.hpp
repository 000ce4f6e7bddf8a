#pragma once
// The encoder workers' scheduling class: bulk work that must never delay the capture
// path (the control thread's telemetry and triggers, the camera threads' frames, Paho's
// network threads). On two cores the two workers otherwise hold both, and a camera
// thread or the control loop woken by a frame or a line waits for a time slice: the
// cycle's "stationary to every kept frame enqueued" and the encoders' own feed suffer
// (issue 12, docs/performance.md). SCHED_BATCH (no wake-up preemption of others) and a
// nice value kBulkNice above the process's let every other thread of the daemon, and
// of the tower, run first; the workers still get every cycle the others leave.
// Linux only; best effort: a refusal is returned and changes nothing else.
// Threads: any; it changes the thread that calls it.

#include <optional>
#include <string>

namespace fg {

/// How much nicer than the process the encoder workers are (the weight ratio of nice
/// +5 to 0 is about 1 to 3 under the kernel's fair scheduler).
inline constexpr int kBulkNice = 5;

/// Makes the calling thread a bulk thread; the error (errno text) when the kernel refused.
std::optional<std::string> make_this_thread_bulk();

/// Makes the calling thread a capture thread: SCHED_FIFO at `priority` (1 to 99; 0 leaves
/// the thread as it is). The capture path (the control loop, each camera's thread) is a
/// few milliseconds of work per cycle that must not wait for a time slice behind the
/// encoders (docs/architecture.md "Threads"). With SCHED_RESET_ON_FORK: a thread it
/// starts (Paho's, Aravis's, a camera's) begins at normal priority, so only the threads
/// that ask are real-time. Best effort: the kernel's refusal (no CAP_SYS_NICE and a lower
/// RLIMIT_RTPRIO, or systemd's RestrictRealtime=) is returned and changes nothing.
std::optional<std::string> make_this_thread_capture(int priority);

}  // namespace fg
