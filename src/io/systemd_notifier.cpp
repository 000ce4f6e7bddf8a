#include "io/systemd_notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace fg {

SystemdNotifier SystemdNotifier::from_environment() {
    SystemdNotifier n;
    const char* socket = std::getenv("NOTIFY_SOCKET");
    n.active_ = socket != nullptr && *socket != '\0';
    std::uint64_t usec = 0;
    // unset_environment = 0: the variables stay for the lifetime of the process, which
    // starts no children that could mistake them for their own.
    if (n.active_ && sd_watchdog_enabled(0, &usec) > 0 && usec > 0)
        n.watchdog_ = std::chrono::microseconds(usec);
    return n;
}

std::optional<std::string> SystemdNotifier::notify(std::string_view assignments) const {
    if (!active_) return std::nullopt;
    const std::string text(assignments);  // sd_notify wants a NUL-terminated string
    const int r = sd_notify(0, text.c_str());
    if (r < 0) return std::string("sd_notify: ") + std::strerror(-r);
    return std::nullopt;
}

}  // namespace fg
