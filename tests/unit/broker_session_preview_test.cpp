// BrokerSession's previews ([delivery] mode = preview) on a fake MqttLink and a manually
// run io_context: best effort, never through the outbox or its journal, counted by the
// link's outcome, never resent.

#include <gtest/gtest.h>

#include "app/broker_session.hpp"
#include "tests/support/fake_mqtt_link.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

const std::string kPreviewRgb = "GGS/FWT/T01/Preview/RGB";

class BrokerSessionPreview : public ::testing::Test {
  protected:
    BrokerSessionPreview() {
        config_.tower.name = "T01";
        config_.mqtt.uris = {"tcp://fake:1883"};
        config_.storage.root = dir_.path().string();
        BrokerSession::Hooks hooks;
        hooks.on_control = [](const std::string&, const std::string&, bool) {};
        hooks.on_connection = [](bool, const std::string&) {};
        session_ = std::make_unique<BrokerSession>(io_, config_, hooks, links_.factory(io_));
        session_->start();
    }
    void poll() {
        io_.restart();
        io_.poll();
    }
    FakeMqttLink& link() { return links_.last(); }

    TempDir dir_{"fg-broker-preview"};
    Config config_;
    boost::asio::io_context io_;
    FakeMqttLinks links_;
    std::unique_ptr<BrokerSession> session_;
};

TEST_F(BrokerSessionPreview, APreviewIsPublishedOnItsCamerasTopicAtTheGivenQosNotRetained) {
    link().connect();
    poll();
    const std::string payload = std::string("{}\n\xff\x0a", 5);
    ASSERT_TRUE(session_->publish_preview("RGB", payload, 1));
    const auto sent = link().published_on(kPreviewRgb);
    ASSERT_EQ(sent.size(), 1u);
    EXPECT_EQ(sent[0].payload, payload);
    EXPECT_EQ(sent[0].qos, 1);
    EXPECT_FALSE(sent[0].retain);
    EXPECT_EQ(session_->outbox_depth(), 0u) << "a preview is not a CamEvent of the outbox";
    link().ack(sent[0].id);
    poll();
    EXPECT_EQ(session_->previews_sent(), 1u);
    EXPECT_EQ(session_->previews_lost(), 0u);
    EXPECT_EQ(session_->events_published(), 0u);
}

TEST_F(BrokerSessionPreview, WhileDisconnectedAPreviewIsNotSentAndNotQueued) {
    EXPECT_FALSE(session_->publish_preview("RGB", "{}\nxx", 0));
    link().connect();
    poll();
    EXPECT_TRUE(link().published_on(kPreviewRgb).empty()) << "a preview was queued for later";
    EXPECT_EQ(session_->outbox_depth(), 0u);
}

TEST_F(BrokerSessionPreview, AFailedPreviewIsCountedAndNeverResent) {
    link().connect();
    poll();
    ASSERT_TRUE(session_->publish_preview("RGB", "{}\nxx", 0));
    link().fail(link().published_on(kPreviewRgb).at(0).id, "connection lost");
    poll();
    EXPECT_EQ(session_->previews_lost(), 1u);
    EXPECT_EQ(session_->previews_sent(), 0u);
    link().drop("gone");
    link().connect();
    poll();
    EXPECT_EQ(link().published_on(kPreviewRgb).size(), 1u) << "a failed preview was resent";
}

}  // namespace
}  // namespace fg::test
