#include "core/cycle_timing.hpp"

#include <cinttypes>
#include <cstdio>

namespace fg {

namespace {

double ms_between(TimePoint from, TimePoint to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
}

constexpr const char* kMarker = "cycle ";
constexpr const char* kFormat =
    "cycle %" SCNu64 " timing: reaction %lf ms, trigger at %" SCNd64
    " us, overhead %lf ms (stationary to kept frames enqueued %lf ms, settle waits %lf ms)";

}  // namespace

void CycleTiming::on_first_trigger(std::uint64_t cycle, TimePoint stationary, TimePoint issued,
                                   std::int64_t unix_us) {
    CycleTimingRecord r;
    r.cycle = cycle;
    r.reaction_ms = ms_between(stationary, issued);
    r.trigger_unix_us = unix_us;
    open_ = r;
    stationary_ = stationary;
}

std::optional<CycleTimingRecord> CycleTiming::on_finished(std::uint64_t cycle, TimePoint now,
                                                          Millis settle_waits) {
    if (!open_ || open_->cycle != cycle) return std::nullopt;
    CycleTimingRecord r = *open_;
    open_.reset();
    r.enqueued_ms = ms_between(stationary_, now);
    r.settle_waits_ms = static_cast<double>(settle_waits.count());
    r.overhead_ms = r.enqueued_ms - r.settle_waits_ms;
    return r;
}

std::string format_cycle_timing(const CycleTimingRecord& r) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "cycle %" PRIu64 " timing: reaction %.3f ms, trigger at %" PRId64
                  " us, overhead %.3f ms (stationary to kept frames enqueued %.3f ms, settle "
                  "waits %.0f ms)",
                  r.cycle, r.reaction_ms, r.trigger_unix_us, r.overhead_ms, r.enqueued_ms,
                  r.settle_waits_ms);
    return buf;
}

std::optional<CycleTimingRecord> parse_cycle_timing(std::string_view line) {
    // The marker may occur earlier in the line (the logger's prefix has none, but be exact):
    // try each occurrence.
    for (std::size_t at = line.find(kMarker); at != std::string_view::npos;
         at = line.find(kMarker, at + 1)) {
        const std::string text(line.substr(at));
        CycleTimingRecord r;
        if (std::sscanf(text.c_str(), kFormat, &r.cycle, &r.reaction_ms, &r.trigger_unix_us,
                        &r.overhead_ms, &r.enqueued_ms, &r.settle_waits_ms) == 6) {
            return r;
        }
    }
    return std::nullopt;
}

}  // namespace fg
