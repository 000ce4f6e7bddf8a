#pragma once
// Whether this process may make a thread real-time (io/thread_priority.hpp): root
// (CAP_SYS_NICE) or an RLIMIT_RTPRIO of at least 1. CI runs as root.

#include <sys/resource.h>
#include <unistd.h>

namespace fg::test {

inline bool may_be_realtime() {
    rlimit rt{};
    return ::geteuid() == 0 || (::getrlimit(RLIMIT_RTPRIO, &rt) == 0 && rt.rlim_cur >= 1);
}

}  // namespace fg::test
