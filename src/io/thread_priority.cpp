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

std::optional<std::string> make_this_thread_capture(int priority) {
    if (priority == 0) return std::nullopt;
    sched_param param{};
    param.sched_priority = priority;
    // Linux: pid 0 is the calling thread, and this call (unlike pthread_setschedparam)
    // takes the reset-on-fork flag.
    if (::sched_setscheduler(0, SCHED_FIFO | SCHED_RESET_ON_FORK, &param) != 0)
        return "SCHED_FIFO " + std::to_string(priority) + ": " + std::strerror(errno);
    return std::nullopt;
}

}  // namespace fg
