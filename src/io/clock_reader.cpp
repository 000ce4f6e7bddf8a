#include "io/clock_reader.hpp"

#include <sys/timex.h>

#include <cerrno>
#include <cstring>

#include "io/wall_clock.hpp"

namespace fg {

ClockReading read_clock() {
    ClockReading r;
    r.wall_ms = unix_now_ms();
    struct timex tx {};
    tx.modes = 0;  // read only
    const int state = ::ntp_adjtime(&tx);
    if (state < 0) {
        r.sync = ClockSync::Unknown;
        r.sync_error = std::string("adjtimex: ") + std::strerror(errno);
    } else {
        const bool unsynced = (tx.status & STA_UNSYNC) != 0 || state == TIME_ERROR;
        r.sync = unsynced ? ClockSync::Unsynced : ClockSync::Synced;
    }
    return r;
}

}  // namespace fg
