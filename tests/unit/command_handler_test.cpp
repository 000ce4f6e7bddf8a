// CommandHandler: one Command payload in, exactly one CommandAck out; retained
// and malformed payloads are refused before anything runs, and counted.
// (Against the real daemon and mosquitto: tests/e2e/control_e2e_test.cpp.)

#include "app/command_handler.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <vector>

namespace fg {
namespace {

using Json = nlohmann::json;

class CommandHandlerTest : public ::testing::Test {
  protected:
    CommandHandler handler_{CommandHandler::Hooks{
        [this](const OperatorCommand& cmd, const std::string& source) {
            ran_.push_back(std::string(command_name(cmd)) + " from " + source);
            return result_;
        },
        [this](const std::string& payload) { acks_.push_back(Json::parse(payload)); }}};
    CommandResult result_ = CommandResult::success();
    std::vector<std::string> ran_;
    std::vector<Json> acks_;
};

TEST_F(CommandHandlerTest, AValidCommandRunsOnceAndIsAcknowledgedWithItsId) {
    handler_.on_message(R"({"cmd":"point","heading":12.5,"id":"p1"})", false);
    EXPECT_EQ(ran_, std::vector<std::string>{"point from mqtt"});
    ASSERT_EQ(acks_.size(), 1u);
    EXPECT_EQ(acks_[0], Json({{"id", "p1"}, {"ok", true}}));
    EXPECT_EQ(handler_.refused(), 0u);
}

TEST_F(CommandHandlerTest, ARefusalByTheTowerIsAcknowledgedButNotCountedHere) {
    result_ = CommandResult::failure("homing is already running");
    handler_.on_message(R"({"cmd":"init","id":7})", false);
    ASSERT_EQ(acks_.size(), 1u);
    EXPECT_EQ(acks_[0], Json({{"id", 7}, {"ok", false}, {"error", "homing is already running"}}));
    EXPECT_EQ(handler_.refused(), 0u) << "Daemon::execute logs and reports its own refusals";
}

TEST_F(CommandHandlerTest, ARetainedCommandIsNeverRunAndIsRefusedWithTheReason) {
    handler_.on_message(R"({"cmd":"capture","id":"c1"})", true);
    EXPECT_TRUE(ran_.empty());
    ASSERT_EQ(acks_.size(), 1u);
    EXPECT_EQ(acks_[0].at("id"), "c1");
    EXPECT_EQ(acks_[0].at("ok"), false);
    EXPECT_NE(acks_[0].at("error").get<std::string>().find("refused a retained capture"),
              std::string::npos)
        << acks_[0];
    EXPECT_EQ(handler_.refused(), 1u);
}

TEST_F(CommandHandlerTest, AMalformedPayloadIsRefusedKeepingTheIdItCouldRead) {
    handler_.on_message(R"({"cmd":"reboot","id":"t8"})", false);
    handler_.on_message("not json", false);
    EXPECT_TRUE(ran_.empty());
    ASSERT_EQ(acks_.size(), 2u);
    EXPECT_EQ(acks_[0].at("id"), "t8");
    EXPECT_NE(acks_[0].at("error").get<std::string>().find("unknown cmd \"reboot\""),
              std::string::npos)
        << acks_[0];
    EXPECT_TRUE(acks_[1].at("id").is_null());
    EXPECT_EQ(acks_[1].at("ok"), false);
    EXPECT_EQ(handler_.refused(), 2u);
}

TEST_F(CommandHandlerTest, ARepeatedIdRunsOnceButAListingIsNotRememberedAndRunsAgain) {
    handler_.on_message(R"({"cmd":"capture","id":"r1"})", false);
    handler_.on_message(R"({"cmd":"capture","id":"r1"})", false);
    EXPECT_EQ(ran_, std::vector<std::string>{"capture from mqtt"});
    // A `files` page may be 25 KB: kept for every id, a chatty station would fill memory.
    result_.listing = FileListing{{"RGB/1.jxl"}, std::nullopt};
    handler_.on_message(R"({"cmd":"files","id":"l1"})", false);
    handler_.on_message(R"({"cmd":"files","id":"l1"})", false);
    EXPECT_EQ(ran_, (std::vector<std::string>{"capture from mqtt", "files from mqtt",
                                              "files from mqtt"}));
    ASSERT_EQ(acks_.size(), 4u);
    EXPECT_EQ(acks_[3].at("files"), Json::array({"RGB/1.jxl"}));
}

}  // namespace
}  // namespace fg
