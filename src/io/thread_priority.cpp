#include "io/thread_priority.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fg {

std::optional<std::string> make_this_thread_bulk() {
    const sched_param none{};
    if (const int err = ::pthread_setschedparam(::pthread_self(), SCHED_BATCH, &none))
        return std::string("SCHED_BATCH: ") + std::strerror(err);
    // Linux's nice value is per thread: PRIO_PROCESS with a thread id sets that thread's.
    const auto tid = static_cast<id_t>(::gettid());
    errno = 0;
    const int nice = ::getpriority(PRIO_PROCESS, tid);
    if (errno != 0) return std::string("getpriority: ") + std::strerror(errno);
    if (::setpriority(PRIO_PROCESS, tid, nice + kBulkNice) != 0)
        return std::string("setpriority: ") + std::strerror(errno);
    return std::nullopt;
}

}  // namespace fg
