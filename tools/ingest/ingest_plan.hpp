#pragma once
// firegimbal-ingest's decisions (docs/ingest.md): which messages it takes, and what the
// periodic scan does with a file being staged: wait, claim it, ask its tower for the
// missing chunks (`fetch`), or give it up. Pure: time passed in (wall-clock Unix ms,
// since the staging area's times are file times that several workers compare).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/image_chunk.hpp"
#include "core/time.hpp"

namespace fg::ingest {

/// What the topics say. `GGS/FWT/<tower>/CamEvent`, `.../Image/<camera>`, `.../CommandAck`,
/// `.../Availability`.
struct Topic {
    enum class Kind { CamEvent, Image, CommandAck, Availability, Other };
    Kind kind = Kind::Other;
    std::string tower;
    std::string camera;  ///< Image only
};
Topic parse_topic(std::string_view topic);

/// The subscriptions: plain, or `$share/<group>/...` when group is not empty; the last,
/// Availability, is never shared: its retained messages (a broker sends none to a shared
/// subscription) name every tower, the ones catch_up.hpp lists.
std::vector<std::string> subscriptions(const std::string& group);

/// The image a CamEvent announces (its "id", else "tower" + "file"), or why not.
std::variant<ImageId, std::string> parse_cam_event(std::string_view payload);

/// Why a chunk parsed from `topic` may not be taken (its id names another tower or
/// camera than the topic, so one tower cannot write into another's archive); empty: ok.
std::string chunk_topic_problem(const Topic& topic, const ImageId& id);

/// The fetch Command for `id` (docs/delivery.md "Fetch"): the listed chunks, or the whole
/// file when `chunks` is empty. Its "id" is fetch_command_id(id, attempt).
std::string fetch_command(const ImageId& id, const std::vector<std::uint32_t>& chunks,
                          std::uint32_t attempt);
std::string fetch_command_id(const ImageId& id, std::uint32_t attempt);

/// A CommandAck answering one of our fetches: which image, and the tower's error
/// (empty when ok). nullopt: not ours or not a CommandAck.
struct FetchAck {
    ImageId id;
    bool ok = true;
    std::string error;
};
std::optional<FetchAck> parse_fetch_ack(std::string_view payload);

/// One staging folder as the scan saw it.
struct StagedFile {
    std::optional<std::uint32_t> count;   ///< from the layout; nullopt: no chunk yet
    std::vector<std::uint32_t> present;   ///< indices staged, ascending, no repeats
    std::optional<UnixMs> expected_at;    ///< when its CamEvent was seen
    UnixMs last_activity = 0;             ///< newest chunk or marker (file times)
    std::uint32_t fetches = 0;            ///< fetch attempts sent so far
    std::optional<UnixMs> last_fetch_at;  ///< when the last one was sent
};

struct FetchPolicy {
    bool enabled = true;         ///< [ingest] fetch
    Millis after{30'000};        ///< [ingest] fetch_after_s
    std::uint32_t attempts = 5;  ///< [ingest] fetch_attempts
};

struct Wait {};
struct Claim {};  ///< every chunk is staged: assemble it
struct Fetch {
    std::vector<std::uint32_t> chunks;  ///< empty: the whole file
    std::uint32_t attempt = 1;          ///< 1-based
};
struct GiveUp {
    std::string why;
};
using ScanAction = std::variant<Wait, Claim, Fetch, GiveUp>;

/// The indices of [0, count) not in `present` (ascending).
std::vector<std::uint32_t> missing_chunks(std::uint32_t count,
                                          const std::vector<std::uint32_t>& present);

/// What to do with a staged file now. A file is fetched when it is known to exist (its
/// CamEvent, or a chunk with the layout) and nothing happened for `after` (no chunk, no
/// fetch); it is given up once `attempts` fetches were sent and the last one's wait ran
/// out. With fetching off a file waits for its chunks for ever.
ScanAction decide(const StagedFile& f, const FetchPolicy& policy, UnixMs now);

}  // namespace fg::ingest
