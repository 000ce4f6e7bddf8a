#pragma once
// Reads the wall clock and the kernel's NTP sync flag for core/clock_trust.
// ntp_adjtime with modes = 0 only reads (any user may; no CAP_SYS_TIME), and
// works in containers, where it reports the host's state. STA_UNSYNC, or a
// return of TIME_ERROR, means "not synchronised"; a refused call (a seccomp
// filter) leaves the state Unknown with the error text.
//
// Under libfaketime the wall clock is faked but adjtimex is not: the sync flag
// is the real machine's.

#include "core/clock_trust.hpp"

namespace fg {

/// One reading of the wall clock and the sync flag.
ClockReading read_clock();

}  // namespace fg
