#pragma once
// Catching up (docs/ingest.md "Catching up"): a broker that acknowledged a tower's
// CamEvent and chunks and then died before handing them on (a crash, a restart without
// persistence) leaves a file that no worker ever heard of, so no fetch asks for it. So
// every `interval` each worker asks each tower it knows for the names of its saved
// images (the `files` Command, docs/mqtt-api.md) captured since the tower's cursor and
// at least `settle` ago (younger ones are still on their way), and notes every name that
// is neither archived nor staged as expected: the scan then fetches it as for a CamEvent
// whose chunks never came. A complete answer moves the tower's cursor (kept on disk, so
// a restart does not list everything again) to the span's end; a long answer comes in
// pages. Pure: time passed in, wall-clock Unix ms.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/time.hpp"

namespace fg::ingest {

struct CatchUpPolicy {
    Millis interval{300'000};    ///< [ingest] catch_up_interval_s; 0: never
    Millis settle{60'000};       ///< [ingest] catch_up_settle_s
    Millis horizon{86'400'000};  ///< [ingest] catch_up_horizon_h: how far back a new tower
    bool enabled() const { return interval.count() > 0; }
};

/// Capture times since <= t < until, Unix ms.
struct Span {
    UnixMs since = 0;
    UnixMs until = 0;
    bool operator==(const Span&) const = default;
};

/// What to ask a tower for now: from its cursor (or `horizon` ago when it has none) to
/// `settle` ago; nullopt when that is empty.
std::optional<Span> catch_up_span(std::optional<UnixMs> cursor, const CatchUpPolicy& policy,
                                  UnixMs now);

/// The names one answer holds at most (the tower's limit is 1000).
inline constexpr unsigned kCatchUpPage = 500;

/// The `files` Command for `span`, sent at `now` (its "ts": a copy the broker delivers
/// late is refused by the tower as expired). Its "id" carries the span, so whichever
/// worker of the group gets the answer knows what it answers.
std::string files_command(const Span& span, UnixMs now);

/// A CommandAck answering one of our `files` Commands; nullopt for any other.
struct FilesAck {
    Span span;
    bool ok = true;
    std::string error;
    std::vector<std::string> files;  ///< "<camera>/<ms>.jxl"
    std::optional<UnixMs> next;      ///< the next page's since; nullopt: complete
};
std::optional<FilesAck> parse_files_ack(std::string_view payload);

/// The rest of the span after an answer: the next page when the tower has more (and its
/// `next` lies inside the span, so a confused tower cannot loop us), else nullopt.
std::optional<Span> next_page(const FilesAck& ack);

}  // namespace fg::ingest
