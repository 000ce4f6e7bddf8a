// BrokerSession on a fake MqttLink (tests/support/fake_mqtt_link.hpp) and a
// manually run io_context: the outbox, acknowledgement, resend and flush logic
// without a broker. The journal is the real OutboxStore in a temporary folder.
// (The same paths against a real mosquitto: tests/e2e/delivery_e2e_test.cpp.)

#include "app/broker_session.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/fake_mqtt_link.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
using Json = nlohmann::json;

const std::string kCamEvent = "GGS/FWT/T01/CamEvent";

CamEvent event(const std::string& file) {
    CamEvent e;
    e.tower = "T01";
    e.camera = "RGB";
    e.file = file;
    return e;
}

class BrokerSessionTest : public ::testing::Test {
  protected:
    BrokerSessionTest() {
        config_.tower.name = "T01";
        config_.mqtt.uris = {"tcp://fake:1883"};
        config_.storage.root = dir_.path().string();
    }

    BrokerSession& session() {
        if (!session_) {
            BrokerSession::Hooks hooks;
            hooks.on_control = [this](const std::string& leaf, const std::string& payload,
                                      bool retained) {
                control_.push_back(leaf + "=" + payload + (retained ? " (retained)" : ""));
            };
            hooks.on_connection = [this](bool up, const std::string& reason) {
                connection_.push_back(up ? "up" : "down: " + reason);
            };
            session_ = std::make_unique<BrokerSession>(io_, config_, hooks, links_.factory(io_));
            session_->start();
        }
        return *session_;
    }
    FakeMqttLink& link() { return links_.last(); }
    /// Runs the handlers that are ready (an io_context that ran out of work needs a restart).
    void poll() {
        io_.restart();
        io_.poll();
    }
    /// Runs one handler, waiting up to `timeout` for a timer.
    std::size_t run_one(std::chrono::milliseconds timeout) {
        io_.restart();
        return io_.run_one_for(timeout);
    }
    void connect() {
        link().connect();
        poll();
    }
    std::vector<std::string> sent_files() {
        std::vector<std::string> v;
        for (const auto& p : link().published_on(kCamEvent))
            v.push_back(Json::parse(p.payload).at("file"));
        return v;
    }
    /// The broker acknowledges the oldest CamEvent sent so far.
    void ack_first_event() {
        link().ack(link().published_on(kCamEvent).front().id);
        poll();
    }
    /// Asks for the flush; flushed_ counts the callbacks.
    void flush(std::chrono::milliseconds max_wait) {
        session().flush_then(max_wait, [this] { ++flushed_; });
    }
    /// Tears the session down and opens a new one on the same journal (a restart).
    void restart() {
        session_.reset();
        session();
    }

    TempDir dir_{"fg-broker-session"};
    Config config_;
    boost::asio::io_context io_;
    FakeMqttLinks links_;
    std::unique_ptr<BrokerSession> session_;
    std::vector<std::string> control_;
    std::vector<std::string> connection_;
    int flushed_ = 0;
};

TEST_F(BrokerSessionTest, TheLinkIsBuiltFromTheConfigWithPersistentSessionAndControlTopics) {
    session();
    ASSERT_EQ(links_.made(), 1u);
    EXPECT_EQ(link().starts(), 1);
    const MqttSettings& s = link().settings();
    EXPECT_EQ(s.client_id, "firegimbal-T01");
    EXPECT_FALSE(s.clean_session);
    EXPECT_EQ(s.availability_topic, "GGS/FWT/T01/Availability");
    EXPECT_EQ(s.subscriptions,
              (std::vector<std::string>{"GGS/FWT/T01/ControlCode", "GGS/FWT/T01/TargetHDG",
                                        "GGS/FWT/T01/Command"}));
}

TEST_F(BrokerSessionTest, AnEventWhileDisconnectedIsKeptAndSentOnConnectWithSeqAndId) {
    session().publish_event(event("RGB/1.jxl"));
    poll();
    EXPECT_TRUE(link().published().empty());
    EXPECT_EQ(session().outbox_depth(), 1u);

    connect();
    ASSERT_EQ(link().published_on(kCamEvent).size(), 1u);
    const auto p = link().published_on(kCamEvent).front();
    EXPECT_EQ(p.qos, 1);
    EXPECT_FALSE(p.retain);
    const Json j = Json::parse(p.payload);
    EXPECT_EQ(j.at("seq"), 1);
    EXPECT_EQ(j.at("id"), "T01/RGB/1.jxl");
    EXPECT_EQ(connection_, std::vector<std::string>{"up"});
}

TEST_F(BrokerSessionTest, AnAcknowledgedEventLeavesTheOutboxAndIsCounted) {
    session();
    connect();
    session().publish_event(event("RGB/1.jxl"));
    EXPECT_EQ(session().outbox_depth(), 1u) << "in flight until the broker acknowledges";
    ack_first_event();
    EXPECT_EQ(session().outbox_depth(), 0u);
    EXPECT_EQ(session().events_published(), 1u);
}

TEST_F(BrokerSessionTest, InFlightEventsAreResentInOrderAfterTheConnectionDrops) {
    session();
    connect();
    for (const char* f : {"RGB/1.jxl", "RGB/2.jxl", "RGB/3.jxl"})
        session().publish_event(event(f));
    ack_first_event();
    link().drop("keepalive timeout");
    poll();
    EXPECT_FALSE(session().broker_state().connected);
    EXPECT_EQ(session().broker_state().last_error, "keepalive timeout");
    EXPECT_TRUE(session().broker_state().disconnected_since.has_value());

    connect();
    EXPECT_EQ(sent_files(), (std::vector<std::string>{"RGB/1.jxl", "RGB/2.jxl", "RGB/3.jxl",
                                                      "RGB/2.jxl", "RGB/3.jxl"}));
    EXPECT_EQ(session().broker_state().reconnects, 1u);
    EXPECT_EQ(connection_, (std::vector<std::string>{"up", "down: keepalive timeout", "up"}));
}

TEST_F(BrokerSessionTest, AFailedPublishIsResentAfterAPauseNotAtOnce) {
    session();
    connect();
    session().publish_event(event("RGB/1.jxl"));
    link().fail(link().published().back().id, "quota exceeded");
    poll();
    EXPECT_EQ(sent_files().size(), 1u) << "resent at once: a refusing broker would spin the loop";
    // The retry timer is the only work left: run_one() waits for it.
    ASSERT_EQ(run_one(5s), 1u);
    EXPECT_EQ(sent_files(), (std::vector<std::string>{"RGB/1.jxl", "RGB/1.jxl"}));
}

TEST_F(BrokerSessionTest, UnacknowledgedEventsSurviveARestartAndKeepTheirSeq) {
    session();
    connect();
    session().publish_event(event("RGB/1.jxl"));
    session().publish_event(event("RGB/2.jxl"));
    ack_first_event();

    restart();
    EXPECT_EQ(session().outbox_depth(), 1u);
    connect();
    ASSERT_EQ(sent_files(), std::vector<std::string>{"RGB/2.jxl"});
    EXPECT_EQ(Json::parse(link().published_on(kCamEvent).front().payload).at("seq"), 2);
    session().publish_event(event("RGB/3.jxl"));
    EXPECT_EQ(Json::parse(link().published_on(kCamEvent).back().payload).at("seq"), 3);
}

TEST_F(BrokerSessionTest, PastTheOutboxBoundTheOldestAreDroppedAndCounted) {
    config_.mqtt.outbox_max = 2;
    for (const char* f : {"RGB/1.jxl", "RGB/2.jxl", "RGB/3.jxl"})
        session().publish_event(event(f));
    EXPECT_EQ(session().events_dropped(), 1u);
    connect();
    EXPECT_EQ(sent_files(), (std::vector<std::string>{"RGB/2.jxl", "RGB/3.jxl"}));
    restart();  // the dropped one is gone from the journal too
    EXPECT_EQ(session().outbox_depth(), 2u);
}

TEST_F(BrokerSessionTest, StatusAndDirectMessagesAreSentOnlyWhileConnected) {
    session().publish_status("{}");
    session().publish_direct("CommandAck", "{\"ok\":true}", 1, false);
    EXPECT_TRUE(link().published().empty());
    connect();
    session().publish_status("{\"mode\":\"sweep\"}");
    session().publish_direct("CommandAck", "{\"ok\":true}", 1, false);
    ASSERT_EQ(link().published().size(), 2u);
    EXPECT_EQ(link().published()[0].topic, "GGS/FWT/T01/Status");
    EXPECT_TRUE(link().published()[0].retain);
    EXPECT_EQ(link().published()[1].topic, "GGS/FWT/T01/CommandAck");
    EXPECT_FALSE(link().published()[1].retain);
}

TEST_F(BrokerSessionTest, MessagesOnTheTowersTopicsReachTheHookByTheirLeaf) {
    session();
    connect();
    link().deliver("GGS/FWT/T01/ControlCode", "1", true);
    link().deliver("GGS/FWT/T02/ControlCode", "0", false);  // another tower's: ignored
    link().deliver("GGS/FWT/T01/TargetHDG", "45", false);
    poll();
    EXPECT_EQ(control_, (std::vector<std::string>{"ControlCode=1 (retained)", "TargetHDG=45"}));
}

TEST_F(BrokerSessionTest, EveryRefusedConnectIsCountedAndNamed) {
    session();
    link().refuse_connect("not authorized");
    link().refuse_connect("not authorized");
    poll();
    const BrokerState& b = session().broker_state();
    EXPECT_EQ(b.failed_connects, 2u);
    EXPECT_EQ(b.last_error, "cannot connect to tcp://fake:1883: not authorized");
    EXPECT_TRUE(b.last_error_at.has_value());
    EXPECT_EQ(connection_.size(), 2u);
}

TEST_F(BrokerSessionTest, FlushCallsBackOnceEveryEventIsAcknowledged) {
    session();
    connect();
    session().publish_event(event("RGB/1.jxl"));
    flush(10s);
    poll();
    EXPECT_EQ(flushed_, 0);
    ack_first_event();
    EXPECT_EQ(flushed_, 1);
}

TEST_F(BrokerSessionTest, FlushGivesUpAtOnceWhenTheBrokerIsUnreachable) {
    session().publish_event(event("RGB/1.jxl"));
    flush(10s);
    EXPECT_EQ(flushed_, 1);
    EXPECT_EQ(session().outbox_depth(), 1u) << "kept for the next start";
}

TEST_F(BrokerSessionTest, FlushCallsBackAfterMaxWaitWhenTheBrokerNeverAcknowledges) {
    session();
    connect();
    session().publish_event(event("RGB/1.jxl"));
    flush(20ms);
    ASSERT_EQ(run_one(5s), 1u);  // the flush timer
    EXPECT_EQ(flushed_, 1);
    ack_first_event();
    EXPECT_EQ(flushed_, 1) << "called back twice";
}

TEST_F(BrokerSessionTest, StopStopsTheLink) {
    session();
    connect();
    session().stop();
    EXPECT_TRUE(link().stopped());
}

TEST_F(BrokerSessionTest, AnUnusableOutboxFolderIsAConfigErrorNamingTheKey) {
    write_file(dir_.path() / "file", "x");
    config_.mqtt.outbox_dir = (dir_.path() / "file" / "outbox").string();
    try {
        session();
        ADD_FAILURE() << "no error";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("[mqtt] outbox_dir"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fg::test
