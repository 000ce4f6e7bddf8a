#pragma once
// Test support for firegimbal-ingest (docs/ingest.md): a fake tower that publishes
// images in chunks and CamEvents the way `[delivery] mode = full` does, and answers
// `fetch` Commands; and the ingest program under test.
//
//   FakeTower tower("T01", 64 * 1024);
//   tower.connect(broker.uri());
//   const ImageId id = tower.add_file("RGB", 1765572000123, 200'000);
//   for (const auto& p : tower.chunks(id)) tower.publish(tower.image_topic(id), p);
//
// Threads: Paho's callback only queues a received Command; the tower's own responder
// thread publishes the answer (waiting for the broker there, never in the callback).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/image_chunk.hpp"
#include "tests/support/process.hpp"
#include "tests/support/tower_under_test.hpp"  // count_of

namespace mqtt {
class async_client;
}

namespace fg::test {

class FakeTower {
  public:
    FakeTower(std::string tower, std::uint64_t chunk_bytes);
    ~FakeTower();
    FakeTower(const FakeTower&) = delete;
    FakeTower& operator=(const FakeTower&) = delete;

    /// Connects (MQTT 3.1.1, clean session) and subscribes to its Command topic.
    void connect(const std::string& uri);

    /// A file of `bytes` pseudo-random bytes (seeded by its id), remembered for fetches.
    ImageId add_file(const std::string& camera, UnixMs ms, std::size_t bytes);
    const std::string& bytes(const ImageId& id) const;
    /// Every chunk's payload of the file, in index order.
    std::vector<std::string> chunks(const ImageId& id) const;
    std::string image_topic(const ImageId& id) const;
    std::string cam_event(const ImageId& id) const;
    std::string cam_event_topic() const;

    /// QoS 1, waits for the broker's acknowledgement.
    void publish(const std::string& topic, const std::string& payload);
    /// QoS 1, many at once: keeps up to `window` unacknowledged, waits for all at the end.
    void publish_all(const std::vector<std::pair<std::string, std::string>>& messages,
                     std::size_t window = 64);

    /// false: fetch Commands are only recorded, not answered.
    void set_answer_fetches(bool answer) { answer_ = answer; }
    /// The fetch Commands received so far (payloads), oldest first.
    std::vector<std::string> fetches() const;
    /// Waits until at least n fetch Commands arrived.
    bool wait_fetches(std::size_t n, std::chrono::milliseconds timeout) const;

  private:
    void on_command(std::string payload);  // Threads: Paho's
    void respond();                        // the responder thread
    void answer(const std::string& payload);

    std::string tower_;
    std::uint64_t chunk_bytes_;
    std::map<std::string, std::string> files_;  // id text -> bytes
    std::unique_ptr<mqtt::async_client> client_;
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    std::deque<std::string> todo_;
    std::vector<std::string> fetches_;
    std::atomic<bool> answer_{true};  // set by the test thread, read by Paho's
    bool stop_ = false;
    std::thread responder_;
};

/// firegimbal-ingest under test: build/bin/firegimbal-ingest with these flags, its
/// stderr in `log`.
class IngestUnderTest {
  public:
    IngestUnderTest(std::vector<std::string> args, std::filesystem::path log);
    /// Starts it and waits until it logged its subscriptions (throws if not in time).
    void start(std::chrono::milliseconds timeout = std::chrono::seconds(10));
    Process& process() { return process_; }
    /// SIGTERM, then its exit code (nullopt: still running after the timeout).
    std::optional<int> terminate(std::chrono::milliseconds timeout = std::chrono::seconds(10));
    std::string log() const;

  private:
    std::vector<std::string> args_;
    std::filesystem::path log_;
    Process process_;
    std::size_t subscribed_seen_ = 0;
};

/// The value of a sample `name{...} value` in a Prometheus text; -1 when absent.
double metric_value(const std::string& text, const std::string& name);

}  // namespace fg::test
