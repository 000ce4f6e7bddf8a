#pragma once
// When the daemon tells systemd it is ready (sd_notify READY=1): once every
// part that start-up opens has answered once — the serial link and each camera
// reported its first state, online or not — or, failing that, once `patience`
// has passed. A part that is down is still an answer: the daemon runs without
// it and says so in Status; only a part that never answers (a hung open) would
// otherwise keep systemd waiting until it kills the daemon for a start timeout.
// Pure: time is passed in. Control thread only.

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/time.hpp"

namespace fg {

class ServiceReadiness {
  public:
    /// `parts`: the names that must answer ("serial", "camera RGB", ...).
    ServiceReadiness(std::vector<std::string> parts, TimePoint started, Millis patience);

    /// A part's first state report (later ones change nothing). Unknown names are ignored.
    void answered(std::string_view part);

    /// Once: when every part has answered or patience ran out, the parts that never
    /// answered (empty: all did). nullopt before that, and after it was taken.
    std::optional<std::vector<std::string>> take_ready(TimePoint now);

    /// When patience runs out; nullopt once readiness was taken.
    std::optional<TimePoint> deadline() const;
    bool reported() const { return reported_; }

  private:
    std::set<std::string, std::less<>> waiting_;
    TimePoint deadline_;
    bool reported_ = false;
};

}  // namespace fg
