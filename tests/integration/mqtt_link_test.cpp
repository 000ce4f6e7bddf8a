// MqttLink (Paho) against a real mosquitto on a free loopback port: online and
// the Last Will, subscriptions, acknowledged publishes, broker loss, restart
// on the same port (reconnect, resubscribe, `online` again), a broker that is
// absent at start, failover, and a clean stop; a persistent session, MQTT 5,
// a password file re-read on every attempt, and a backlog that drains fast.

#include "io/mqtt_link.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>
#include <condition_variable>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "tests/support/io_thread.hpp"
#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
using boost::asio::ip::tcp;
using test::Mosquitto;
using test::MqttProbe;

constexpr auto kWait = 10s;
const std::string kAvail = "GGS/FWT/T01/Availability";
const std::string kControl = "GGS/FWT/T01/ControlCode";
const std::string kTarget = "GGS/FWT/T01/TargetHDG";
const std::string kEvents = "GGS/FWT/T01/CamEvent";

/// What the link's handlers reported; handlers run on the io thread, the test
/// thread waits on the condition variable.
struct Recorder {
    std::mutex mutex;
    std::condition_variable changed;
    int connects = 0;
    int disconnects = 0;
    std::vector<std::string> connect_failures;
    std::vector<std::uint64_t> delivered;
    std::vector<std::pair<std::uint64_t, std::string>> failed;
    std::vector<test::Received> messages;
    std::vector<std::string> logs;

    template <typename F>
    void update(F f) {
        {
            std::lock_guard<std::mutex> lock(mutex);
            f();
        }
        changed.notify_all();
    }
    template <typename Pred>
    bool wait(Pred pred, std::chrono::milliseconds timeout = kWait) {
        std::unique_lock<std::mutex> lock(mutex);
        return changed.wait_for(lock, timeout, pred);
    }
    bool failed_id(std::uint64_t id) const {
        for (const auto& f : failed)
            if (f.first == id) return true;
        return false;
    }
};

/// Feeds spdlog lines into the Recorder: the link's "cannot connect" warning is
/// the event that proves a connect attempt has failed.
class RecordingSink final : public spdlog::sinks::base_sink<std::mutex> {
  public:
    explicit RecordingSink(Recorder& r) : rec_(r) {}

  protected:
    void sink_it_(const spdlog::details::log_msg& msg) override {
        std::string text(msg.payload.data(), msg.payload.size());
        rec_.update([&] { rec_.logs.push_back(text); });
    }
    void flush_() override {}

  private:
    Recorder& rec_;
};

/// A loopback TCP relay; cut() drops every connection without an MQTT
/// DISCONNECT (what a crashed daemon or a cut cable looks like to the broker)
/// and stops accepting, so the broker must publish the Last Will.
class TcpProxy {
  public:
    explicit TcpProxy(int upstream_port)
        : acceptor_(io_, tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0)),
          upstream_port_(upstream_port),
          work_(boost::asio::make_work_guard(io_)) {
        accept();
        thread_ = std::thread([this] { io_.run(); });
    }
    ~TcpProxy() {
        cut();
        work_.reset();
        io_.stop();
        thread_.join();
    }
    std::string uri() const {
        return "tcp://127.0.0.1:" + std::to_string(acceptor_.local_endpoint().port());
    }
    void cut() {
        std::promise<void> done;
        boost::asio::post(io_, [&] {
            boost::system::error_code ec;
            acceptor_.close(ec);
            for (auto& s : sockets_)
                s->close(ec);
            done.set_value();
        });
        done.get_future().wait();
    }

  private:
    using Socket = std::shared_ptr<tcp::socket>;
    void accept() {
        // Threads: every handler here runs on the proxy's own io thread.
        acceptor_.async_accept([this](boost::system::error_code ec, tcp::socket client) {
            if (ec) return;
            auto down = std::make_shared<tcp::socket>(std::move(client));
            auto up = std::make_shared<tcp::socket>(io_);
            up->connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"),
                                      static_cast<unsigned short>(upstream_port_)),
                        ec);
            if (!ec) {
                sockets_.push_back(down);
                sockets_.push_back(up);
                relay(down, up);
                relay(up, down);
            }
            accept();
        });
    }
    static void relay(Socket from, Socket to) {
        auto buf = std::make_shared<std::array<char, 4096>>();
        from->async_read_some(boost::asio::buffer(*buf), [from, to, buf](auto ec, std::size_t n) {
            if (ec) return close(from, to);
            boost::asio::async_write(*to, boost::asio::buffer(*buf, n),
                                     [from, to, buf](auto ec2, std::size_t) {
                                         if (ec2) return close(from, to);
                                         relay(from, to);
                                     });
        });
    }
    static void close(const Socket& a, const Socket& b) {
        boost::system::error_code ec;
        a->close(ec);
        b->close(ec);
    }

    boost::asio::io_context io_;
    tcp::acceptor acceptor_;
    int upstream_port_;
    boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;  // cut() posts
    std::vector<Socket> sockets_;
    std::thread thread_;
};

class MqttLinkTest : public ::testing::Test {
  protected:
    /// Runs f on the link's io thread (where the link must be called) and waits.
    template <typename F>
    auto on_io(F f) {
        return io_.run(std::move(f));
    }

    MqttLinkTest() {
        sink_ = std::make_shared<RecordingSink>(rec_);
        previous_logger_ = spdlog::default_logger();
        spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", sink_));
    }
    ~MqttLinkTest() override {
        on_io([this] { link_.reset(); });
        io_.stop();
        spdlog::set_default_logger(previous_logger_);
    }

    MqttSettings settings(std::vector<std::string> uris) {
        MqttSettings s;
        s.uris = std::move(uris);
        s.client_id = "fg-link-under-test";
        s.keepalive_s = 5;
        s.reconnect_min = 20ms;
        s.reconnect_max = 200ms;
        s.connect_timeout = 2s;
        s.availability_topic = kAvail;
        s.subscriptions = {kControl, kTarget};
        return s;
    }

    void start_link(MqttSettings s) {
        MqttLink::Handlers h;
        // Threads: all of these run on the io thread (the link posts them there).
        h.on_connected = [this] { rec_.update([&] { ++rec_.connects; }); };
        h.on_disconnected = [this](const std::string&) {
            rec_.update([&] { ++rec_.disconnects; });
        };
        h.on_message = [this](const std::string& t, const std::string& p, bool retained) {
            rec_.update([&] { rec_.messages.push_back({t, p, retained}); });
        };
        h.on_delivered = [this](std::uint64_t id) {
            rec_.update([&] { rec_.delivered.push_back(id); });
        };
        h.on_failed = [this](std::uint64_t id, const std::string& why) {
            rec_.update([&] { rec_.failed.emplace_back(id, why); });
        };
        h.on_connect_failed = [this](const std::string&, const std::string& why) {
            rec_.update([&] { rec_.connect_failures.push_back(why); });
        };
        on_io([&] {
            link_ = make_paho_link(io_.io(), std::move(s), std::move(h));
            link_->start();
        });
    }

    bool wait_connects(int n) {
        return rec_.wait([&] { return rec_.connects >= n; });
    }

    std::uint64_t publish(const std::string& topic, const std::string& payload) {
        return on_io([&] { return link_->publish(topic, payload, 1, false); });
    }

    /// What a ground station that subscribes now sees on Availability (retained).
    std::optional<test::Received> availability_seen_by_newcomer(const Mosquitto& broker,
                                                                const std::string& payload) {
        MqttProbe probe;
        probe.connect(broker.uri());
        probe.subscribe(kAvail);
        return probe.wait_for(MqttProbe::message_is(kAvail, payload), kWait);
    }

    test::IoThread io_;
    Recorder rec_;
    std::shared_ptr<RecordingSink> sink_;
    std::shared_ptr<spdlog::logger> previous_logger_;
    std::unique_ptr<MqttLink> link_;
};

TEST_F(MqttLinkTest, ConnectsAndPublishesOnlineRetained) {
    Mosquitto broker;
    broker.start();
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(wait_connects(1));
    EXPECT_TRUE(link_->connected());
    auto online = availability_seen_by_newcomer(broker, "online");
    ASSERT_TRUE(online);
    EXPECT_TRUE(online->retained);
}

TEST_F(MqttLinkTest, DeliversSubscribedMessagesWithRetainedFlag) {
    Mosquitto broker;
    broker.start();
    MqttProbe operator_console;
    operator_console.connect(broker.uri());
    operator_console.publish(kControl, "1", 1, true);  // retained before the link exists
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(rec_.wait([&] { return !rec_.messages.empty(); }));
    {
        std::lock_guard<std::mutex> lock(rec_.mutex);
        EXPECT_EQ(rec_.messages[0].topic, kControl);
        EXPECT_EQ(rec_.messages[0].payload, "1");
        EXPECT_TRUE(rec_.messages[0].retained);
    }
    operator_console.publish(kTarget, "123.4");
    ASSERT_TRUE(rec_.wait([&] { return rec_.messages.size() >= 2; }));
    std::lock_guard<std::mutex> lock(rec_.mutex);
    EXPECT_EQ(rec_.messages[1].topic, kTarget);
    EXPECT_EQ(rec_.messages[1].payload, "123.4");
    EXPECT_FALSE(rec_.messages[1].retained);
}

TEST_F(MqttLinkTest, AcknowledgedPublishIsDelivered) {
    Mosquitto broker;
    broker.start();
    MqttProbe station;
    station.connect(broker.uri());
    station.subscribe(kEvents);
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(wait_connects(1));
    const auto a = publish(kEvents, R"({"n":1})");
    const auto b = publish(kEvents, R"({"n":2})");
    EXPECT_LT(a, b);
    ASSERT_TRUE(rec_.wait([&] { return rec_.delivered.size() >= 2; }));
    {
        std::lock_guard<std::mutex> lock(rec_.mutex);
        EXPECT_EQ(rec_.delivered, (std::vector<std::uint64_t>{a, b}));
        EXPECT_TRUE(rec_.failed.empty());
    }
    ASSERT_TRUE(station.wait_for(MqttProbe::message_is(kEvents, R"({"n":2})"), kWait));
    const auto got = station.messages();
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].payload, R"({"n":1})");
    EXPECT_FALSE(got[0].retained);
}

TEST_F(MqttLinkTest, BrokerLossFailsPublishesAndRestartReconnectsAndResubscribes) {
    Mosquitto broker;
    broker.start();
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(wait_connects(1));

    broker.stop();
    ASSERT_TRUE(rec_.wait([&] { return rec_.disconnects == 1; }));
    EXPECT_FALSE(link_->connected());
    const auto id = publish(kEvents, "while down");
    ASSERT_TRUE(rec_.wait([&] { return rec_.failed_id(id); }));

    broker.start();  // same port, no persistence: retained `online` and the session are gone
    ASSERT_TRUE(wait_connects(2));
    auto online = availability_seen_by_newcomer(broker, "online");
    ASSERT_TRUE(online);
    EXPECT_TRUE(online->retained);

    MqttProbe operator_console;
    operator_console.connect(broker.uri());
    operator_console.publish(kControl, "0");
    ASSERT_TRUE(rec_.wait([&] {
        for (const auto& m : rec_.messages)
            if (m.topic == kControl && m.payload == "0") return true;
        return false;
    }));
    const auto after = publish(kEvents, "after restart");
    ASSERT_TRUE(rec_.wait([&] {
        return std::find(rec_.delivered.begin(), rec_.delivered.end(), after) !=
               rec_.delivered.end();
    }));
}

TEST_F(MqttLinkTest, InFlightPublishFailsWhenConnectionDies) {
    Mosquitto broker;
    broker.start();
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(wait_connects(1));
    broker.pause();  // the PUBACK never comes
    const auto id = publish(kEvents, "lost in flight");
    broker.kill();  // the connection closes with the message unacknowledged
    // The link reports the failure, then the disconnect, from one callback on the io
    // thread: wait for both, or the check can land between the two.
    ASSERT_TRUE(rec_.wait([&] { return rec_.failed_id(id) && rec_.disconnects >= 1; }));
    std::lock_guard<std::mutex> lock(rec_.mutex);
    EXPECT_TRUE(rec_.delivered.empty());
    EXPECT_EQ(rec_.disconnects, 1);
}

TEST_F(MqttLinkTest, ConnectsOnceAnAbsentBrokerComesUp) {
    Mosquitto broker;  // configured, not started: nothing listens on its port
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(rec_.wait([&] {
        for (const auto& line : rec_.logs)
            if (line.find("cannot connect") != std::string::npos) return true;
        return false;
    }));
    EXPECT_FALSE(link_->connected());
    broker.start();
    ASSERT_TRUE(wait_connects(1));
    EXPECT_TRUE(availability_seen_by_newcomer(broker, "online"));
}

TEST_F(MqttLinkTest, FailsOverToTheNextUri) {
    Mosquitto broker;
    broker.start();
    const std::string dead = "tcp://127.0.0.1:" + std::to_string(test::free_tcp_port());
    start_link(settings({dead, broker.uri()}));
    ASSERT_TRUE(wait_connects(1));
    EXPECT_TRUE(availability_seen_by_newcomer(broker, "online"));
}

TEST_F(MqttLinkTest, StopPublishesOfflineRetained) {
    Mosquitto broker;
    broker.start();
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(wait_connects(1));
    on_io([&] { link_->stop(3s); });
    EXPECT_FALSE(link_->connected());
    auto offline = availability_seen_by_newcomer(broker, "offline");
    ASSERT_TRUE(offline);
    EXPECT_TRUE(offline->retained);
    // Stopped: publishing fails at once and nothing reconnects.
    const auto id = publish(kEvents, "after stop");
    ASSERT_TRUE(rec_.wait([&] { return rec_.failed_id(id); }));
}

TEST_F(MqttLinkTest, LastWillSaysOfflineWhenTheLinkDropsWithoutDisconnect) {
    Mosquitto broker;
    broker.start();
    TcpProxy cable(broker.port());
    MqttProbe station;
    station.connect(broker.uri());
    station.subscribe(kAvail);
    start_link(settings({cable.uri()}));
    ASSERT_TRUE(wait_connects(1));
    ASSERT_TRUE(station.wait_for(MqttProbe::message_is(kAvail, "online"), kWait));
    cable.cut();
    ASSERT_TRUE(station.wait_for(MqttProbe::message_is(kAvail, "offline"), kWait));
    auto offline = availability_seen_by_newcomer(broker, "offline");
    ASSERT_TRUE(offline);
    EXPECT_TRUE(offline->retained);
}

TEST_F(MqttLinkTest, LogsInWithUsernameAndPassword) {
    test::TempDir dir;
    const auto passwords = dir.path() / "passwords";
    auto tool = test::Process::spawn(
        {"/usr/bin/mosquitto_passwd", "-c", "-b", passwords.string(), "tower", "secret"});
    ASSERT_EQ(tool.wait_exit(10s), 0);
    Mosquitto broker(Mosquitto::Options{.allow_anonymous = false,
                                        .extra_config = {"password_file " + passwords.string()}});
    broker.start();

    auto s = settings({broker.uri()});
    s.username = "tower";
    s.password = "wrong";
    start_link(s);
    ASSERT_TRUE(rec_.wait([&] {
        for (const auto& line : rec_.logs)
            if (line.find("cannot connect") != std::string::npos) return true;
        return false;
    }));
    {
        std::lock_guard<std::mutex> lock(rec_.mutex);
        EXPECT_EQ(rec_.connects, 0);
        const bool says_why = std::any_of(rec_.logs.begin(), rec_.logs.end(), [](const auto& l) {
            return l.find("cannot connect") != std::string::npos &&
                   l.find("not authorized") != std::string::npos;
        });
        EXPECT_TRUE(says_why);
    }

    s.password = "secret";
    start_link(s);
    ASSERT_TRUE(wait_connects(1));
}

TEST_F(MqttLinkTest, ReportsEveryRefusedLoginAndRereadsThePasswordFile) {
    test::TempDir dir;
    const auto passwords = dir.path() / "passwords";
    Mosquitto::add_password(passwords, "tower", "secret");
    Mosquitto broker(Mosquitto::Options{.allow_anonymous = false,
                                        .extra_config = {"password_file " + passwords.string()}});
    broker.start();
    const auto pw_file = dir.path() / "tower.pw";
    test::write_file(pw_file, "wrong\n");
    auto s = settings({broker.uri()});
    s.username = "tower";
    s.password_file = pw_file.string();
    start_link(s);
    // Every attempt is reported, not only the first of its kind.
    ASSERT_TRUE(rec_.wait([&] { return rec_.connect_failures.size() >= 3; }));
    {
        std::lock_guard<std::mutex> lock(rec_.mutex);
        EXPECT_EQ(rec_.connects, 0);
        for (const auto& why : rec_.connect_failures)
            EXPECT_NE(why.find("refused: not authorized"), std::string::npos) << why;
    }
    test::write_file(pw_file, "secret\r\n");  // fixed while running; CRLF tolerated
    ASSERT_TRUE(wait_connects(1));
}

TEST_F(MqttLinkTest, PersistentSessionKeepsQueuedMessagesWhileAway) {
    Mosquitto broker;
    broker.start();
    start_link(settings({broker.uri()}));  // clean_session = false by default
    ASSERT_TRUE(wait_connects(1));
    on_io([&] { link_->stop(2s); });
    MqttProbe console;
    console.connect(broker.uri());
    console.publish(kControl, "1", 1, false);  // not retained: only a session keeps it
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(rec_.wait([&] { return !rec_.messages.empty(); }));
    std::lock_guard<std::mutex> lock(rec_.mutex);
    EXPECT_EQ(rec_.messages[0].topic, kControl);
    EXPECT_EQ(rec_.messages[0].payload, "1");
}

TEST_F(MqttLinkTest, SpeaksMqtt5) {
    Mosquitto broker;
    broker.start();
    MqttProbe station;
    station.connect(broker.uri());
    station.subscribe(kEvents);
    auto s = settings({broker.uri()});
    s.mqtt_version = 5;
    start_link(s);
    ASSERT_TRUE(wait_connects(1));
    const auto id = publish(kEvents, "v5");
    ASSERT_TRUE(rec_.wait([&] { return !rec_.delivered.empty(); }));
    EXPECT_EQ(rec_.delivered.front(), id);
    EXPECT_TRUE(station.wait_for(MqttProbe::message_is(kEvents, "v5"), kWait));
    broker.stop();  // mosquitto's stdout log is flushed at exit; it names the protocol level
    EXPECT_NE(test::read_file(broker.log_path()).find("as fg-link-under-test (p5"),
              std::string::npos)
        << test::read_file(broker.log_path());
}

TEST_F(MqttLinkTest, ABacklogOfThousandsDrainsInSeconds) {
    Mosquitto broker;
    broker.start();
    start_link(settings({broker.uri()}));
    ASSERT_TRUE(wait_connects(1));
    constexpr std::size_t kBacklog = 5000;
    const std::string payload(300, 'e');
    const auto t0 = std::chrono::steady_clock::now();
    on_io([&] {
        for (std::size_t i = 0; i < kBacklog; ++i)
            link_->publish(kEvents, payload, 1, false);
        return 0;
    });
    const bool all = rec_.wait([&] { return rec_.delivered.size() >= kBacklog; }, 20s);
    {
        std::lock_guard<std::mutex> lock(rec_.mutex);
        ASSERT_TRUE(all) << rec_.delivered.size() << " delivered, " << rec_.failed.size()
                         << " failed, first: "
                         << (rec_.failed.empty() ? "" : rec_.failed[0].second);
    }
    const auto took = std::chrono::steady_clock::now() - t0;
    EXPECT_LT(took, 10s) << "a window of one message per round trip would take minutes";
    std::lock_guard<std::mutex> lock(rec_.mutex);
    EXPECT_TRUE(rec_.failed.empty());
}

TEST(MqttLinkSettings, RejectsAKeyWithoutACertificateAndAnUnknownVersion) {
    boost::asio::io_context io;
    MqttSettings s;
    s.uris = {"ssl://127.0.0.1:8883"};
    s.availability_topic = kAvail;
    s.key_file = "/k.pem";
    try {
        make_paho_link(io, s, {});
        FAIL() << "key_file without cert_file accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("cert_file"), std::string::npos) << e.what();
    }
    s.key_file.clear();
    s.mqtt_version = 3;
    EXPECT_THROW(make_paho_link(io, s, {}), std::invalid_argument);
}

TEST(MqttLinkSettings, RejectsBadSettingsNamingThem) {
    boost::asio::io_context io;
    MqttSettings s;
    s.availability_topic = kAvail;
    try {
        make_paho_link(io, s, {});
        FAIL() << "no URI accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("[mqtt] uri"), std::string::npos) << e.what();
    }
    s.uris = {"http://127.0.0.1:1883"};
    try {
        make_paho_link(io, s, {});
        FAIL() << "http:// accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("http://127.0.0.1:1883"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("tcp://"), std::string::npos);
    }
    s.uris = {"tcp://127.0.0.1:1883"};
    s.reconnect_min = 5s;
    s.reconnect_max = 1s;
    EXPECT_THROW(make_paho_link(io, s, {}), std::invalid_argument);
}

}  // namespace
}  // namespace fg
