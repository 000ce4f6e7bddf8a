#include "core/live_status_json.hpp"

#include "core/civil_date.hpp"

namespace fg {

namespace {

using OrderedJson = nlohmann::ordered_json;

OrderedJson text_or_null(const std::string& s) {
    return s.empty() ? OrderedJson(nullptr) : OrderedJson(s);
}

}  // namespace

void add_live_status(const LiveStatus& s, OrderedJson& j) {
    const ClockTrust& c = s.clock;
    j["clock"] = {{"trusted", c.trusted},
                  {"reason", text_or_null(c.reason)},
                  {"synced", c.synced ? OrderedJson(*c.synced) : OrderedJson(nullptr)},
                  {"unsynced", c.policy == ClockPolicy::Hold ? "hold" : "flag"},
                  {"earliest", format_iso_date(c.earliest_ms / kMsPerDay)}};
    const ReloadStatus& r = s.reload;
    j["reload"] = {{"reloads", r.reloads},
                   {"failures", r.failures},
                   {"last_at", r.last_at ? OrderedJson(*r.last_at) : OrderedJson(nullptr)},
                   {"last_error", text_or_null(r.last_error)},
                   {"restart_needed", r.restart_needed}};
    j["metrics"] = {{"last_error", text_or_null(s.metrics_error)}};
}

}  // namespace fg
