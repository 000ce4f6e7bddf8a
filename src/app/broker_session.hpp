#pragma once
// The daemon's side of MQTT: the MqttLink, the durable Outbox that holds
// CamEvents until the broker acknowledges them, retained Status publishing,
// and the broker connection state that Status reports.
//
// Delivery: a CamEvent gets its per-tower `seq` and its `id`, is appended to
// the journal (fsync) and only then handed to the link; it leaves the
// journal when the broker acknowledges it. At start-up the journal's
// messages are sent again, oldest first. So: at least once, in order.
//
// The link is injected (MqttLinkFactory): the daemon's wiring builds the Paho
// one, unit tests a fake (tests/support/fake_mqtt_link.hpp) that they drive by
// hand on a manually run io_context.
//
// Threads: every method and hook runs on the io_context's thread (the link
// posts its callbacks there).

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "app/image_lane.hpp"
#include "core/config.hpp"
#include "core/messages.hpp"
#include "core/outbox.hpp"
#include "io/mqtt_link.hpp"
#include "io/outbox_store.hpp"

namespace fg {

class BrokerSession {
  public:
    struct Hooks {
        std::function<void(const std::string& leaf, const std::string& payload, bool retained)>
            on_control;  ///< a message on a subscribed topic, by its leaf ("ControlCode")
        /// Connected, disconnected, and every failed connect attempt (connected = false).
        std::function<void(bool connected, const std::string& reason)> on_connection;
        /// The outbox journal could not be written (disk full...); may be empty.
        std::function<void(const std::string& error)> on_error = nullptr;
        /// A CamEvent for `file` ("<CAMERA>/<ms>.jxl") entered the outbox (true: sent or
        /// restored from the journal, not yet acknowledged) or left it (false: acknowledged
        /// or dropped); storage retention keeps such images longest. May be empty.
        std::function<void(const std::string& file, bool in_outbox)> on_event_file = nullptr;
        /// The same for a file with image chunks waiting in the image lane (issue 14).
        std::function<void(const std::string& file, bool pending)> on_image_file = nullptr;
    };

    /// Reads [mqtt] password_file, opens the outbox journal and makes the link
    /// with `make_link` (throws ConfigError naming the key when any cannot be used).
    BrokerSession(boost::asio::io_context& io, const Config& config, Hooks hooks,
                  const MqttLinkFactory& make_link);
    ~BrokerSession();

    void start();
    /// Assigns e.seq and e.id, records the event durably, then publishes it.
    void publish_event(CamEvent event);
    void publish_status(const std::string& json);
    /// A message that needs no outbox (an ack, a reply): sent now if connected, else dropped.
    void publish_direct(const std::string& leaf, const std::string& payload, int qos, bool retain);
    /// Issue 14: a preview on Preview/<camera>, best effort and never through the outbox (a
    /// broker outage must not queue megabytes): false, and nothing sent, while disconnected.
    /// The link's outcome is counted in previews_sent() / previews_lost().
    bool publish_preview(const std::string& camera, const std::string& payload, int qos);
    /// Issue 14, mode = full: queues every chunk of a saved file (durably) on the image lane,
    /// sent after the CamEvents (app/image_lane.hpp).
    void publish_image(const std::string& file, std::uint64_t bytes, const std::string& sha256);
    /// The `fetch` command: queues the file's chunks asked for, whatever the mode.
    CommandResult fetch(const op::Fetch& request);
    /// SIGHUP: [delivery] chunk_kb and max_kbps.
    void set_image_limits(const Config& config);
    const ImageLane& images() const { return *images_; }
    /// Calls `done` once every CamEvent is acknowledged, or after `max_wait`.
    void flush_then(std::chrono::milliseconds max_wait, std::function<void()> done);
    /// Publishes `offline` and disconnects (bounded wait).
    void stop();

    std::size_t outbox_depth() const { return outbox_.size(); }
    std::size_t outbox_bytes() const { return outbox_.bytes(); }
    std::uint64_t events_published() const { return events_published_; }
    std::uint64_t events_dropped() const { return outbox_.dropped(); }
    BrokerState broker_state() const { return state_; }
    std::uint64_t previews_sent() const { return previews_sent_; }  ///< the link reported sent
    std::uint64_t previews_lost() const { return previews_lost_; }  ///< the link reported failed
    /// The outbox journal (start-up reconcile reads and extends its per-camera watermarks).
    OutboxStore& journal() { return *store_; }
    /// The journal file was lost (OutboxStore::lost()): writes the outbox there again.
    /// Control thread.
    void rewrite_journal();

  private:
    void restore_from_journal();
    void pump();
    void on_connected();
    void on_delivered(std::uint64_t id);
    void on_failed(std::uint64_t id, const std::string& reason);
    void on_disconnected(const std::string& reason);
    void on_connect_failed(const std::string& uri, const std::string& reason);
    void forget_evicted();
    void journal_result(const std::string& error);
    void track_file(std::uint64_t seq, std::string file);
    void settle_file(std::uint64_t seq);
    void check_flushed();

    boost::asio::io_context& io_;
    std::string tower_;
    Hooks hooks_;
    Outbox outbox_;
    std::unique_ptr<OutboxStore> store_;
    std::unique_ptr<MqttLink> link_;
    std::unique_ptr<ImageLane> images_;
    std::unordered_map<std::uint64_t, std::uint64_t> seq_by_publish_id_;
    std::unordered_map<std::uint64_t, std::string> file_by_seq_;  ///< CamEvents in the outbox
    std::uint64_t events_published_ = 0;
    std::unordered_set<std::uint64_t> preview_ids_;  ///< previews the link has not settled
    std::uint64_t previews_sent_ = 0;
    std::uint64_t previews_lost_ = 0;
    BrokerState state_;
    bool ever_connected_ = false;
    std::function<void()> flushed_;
    boost::asio::steady_timer flush_timer_;
    boost::asio::steady_timer retry_timer_;
};

}  // namespace fg
