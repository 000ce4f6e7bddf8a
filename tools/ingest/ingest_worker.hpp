#pragma once
// One ingest worker's behaviour: what it does with each message (stage a chunk, note a
// CamEvent, read a fetch's answer) and on each periodic scan of the staging area (claim
// complete files, recover stale claims, ask towers for missing chunks, give up, and
// now and then ask each tower which images it holds, catch_up.hpp).
// Decisions are ingest_plan's; the disk is StagingArea's; fetches go out through
// a FetchSender (the MQTT client, or a test's fake).
//
// Threads: on_message runs on Paho's callback thread and does all its disk work before
// returning (Paho acknowledges the message, and reads the next, only then); scan runs
// on the scan thread. The two share only the atomic counters and the disk, whose
// protocol is safe between processes anyway. wait_idle() (any thread) returns once no
// on_message is running and none will start (the shutdown's "finish the message in hand").

#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "assembler.hpp"
#include "catch_up.hpp"
#include "core/rate_limiter.hpp"
#include "ingest_config.hpp"
#include "ingest_metrics.hpp"
#include "ingest_plan.hpp"
#include "staging_area.hpp"

namespace fg::ingest {

class FetchSender {
  public:
    virtual ~FetchSender() = default;
    /// Publishes QoS 1 without waiting; false when not connected (nothing was sent).
    virtual bool send(const std::string& topic, const std::string& payload) = 0;
};

class IngestWorker {
  public:
    IngestWorker(const Settings& settings, FetchSender& sender, Counters& counters);

    void on_message(const std::string& topic, std::string_view payload, UnixMs now);
    void scan(UnixMs now);
    void wait_idle();

  private:
    void on_chunk(const Topic& topic, std::string_view payload, UnixMs now);
    void on_cam_event(std::string_view payload, UnixMs now);
    void on_ack(const Topic& topic, std::string_view payload, UnixMs now);
    void on_fetch_ack(std::string_view payload);
    void on_files_ack(const std::string& tower, const FilesAck& ack, UnixMs now);
    /// Scan thread: every catch_up.interval, a listing of each known tower.
    void catch_up(UnixMs now);
    bool send_listing(const std::string& tower, const Span& span, UnixMs now);
    void complete(const ImageId& id, UnixMs now);
    void act(const StagingArea::Scanned& s, UnixMs now);
    void fetch(const ImageId& id, const Fetch& f, UnixMs now);
    /// From the message callback: the next scan sends it. Paho C 1.3.12 under TSan
    /// reports a publish from inside its callback (a mutex unlocked by another thread
    /// than the one that locked it, inside libpaho-mqtt3as); the daemon never does it either.
    void fetch_soon(const ImageId& id, const Fetch& f);
    void give_up(const ImageId& id, const std::string& why);
    void reject(const std::string& why, TimePoint now);

    const Settings& settings_;
    FetchSender& sender_;
    Counters& counters_;
    StagingArea staging_;
    std::mutex busy_;  ///< held by on_message; wait_idle takes it for good
    bool stopped_ = false;
    RateLimiter reject_log_{std::chrono::seconds(10)};  ///< on_message's thread only
    std::mutex soon_mutex_;
    std::vector<std::pair<ImageId, Fetch>> soon_;           ///< fetch_soon's, for the next scan
    std::vector<std::pair<std::string, Span>> pages_soon_;  ///< next pages, for the next scan
    std::set<std::string> towers_seen_;  ///< guarded by soon_mutex_: towers that sent to us
    UnixMs next_catch_up_ = 0;           ///< scan thread only
    std::set<std::string> listed_;       ///< scan thread only: towers asked since the start
    RateLimiter listing_log_{std::chrono::minutes(10)};  ///< on_message's thread only
};

}  // namespace fg::ingest
