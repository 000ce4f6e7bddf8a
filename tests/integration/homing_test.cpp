// Homing over the real SerialLink (issue 9 item 5): with the port closed, the sequence
// fails at once with the reason instead of waiting 60 s and reporting `done` having
// sent nothing; a port that closes during the wait fails the remaining steps.

#include "app/homing.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <filesystem>
#include <future>
#include <thread>

#include "io/serial_link.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr auto kTimeout = 10s;

class HomingFixture : public ::testing::Test {
  protected:
    /// Builds the link on `device` and a Homing with `wait` that sends through it.
    void make(const fs::path& device, std::chrono::milliseconds wait) {
        on_io([&] {
            SerialSettings s;
            s.device = device.string();
            s.reopen_min = 20ms;
            s.reopen_max = 100ms;
            link_ = std::make_unique<SerialLink>(
                io_, s, SerialLink::Handlers{[](std::string_view) {}, {}, {}});
            link_->start();
            homing_ = std::make_unique<Homing>(
                io_, wait, [this](const std::string& line) { return link_->send(line); });
        });
    }
    void on_io(std::function<void()> f) {
        std::promise<void> done;
        boost::asio::post(io_, [&] {
            f();
            done.set_value();
        });
        ASSERT_EQ(done.get_future().wait_for(kTimeout), std::future_status::ready);
    }
    void TearDown() override {
        on_io([this] {
            homing_.reset();
            link_.reset();
        });
        guard_.reset();
        thread_.join();
    }

    test::TempDir dir_{"fg-homing"};
    boost::asio::io_context io_;
    boost::asio::executor_work_guard<boost::asio::io_context::executor_type> guard_ =
        boost::asio::make_work_guard(io_);
    std::thread thread_{[this] { io_.run(); }};
    std::unique_ptr<SerialLink> link_;
    std::unique_ptr<Homing> homing_;
};

TEST_F(HomingFixture, OnAClosedPortHomingFailsAtOnceWithTheReasonInsteadOfReportingDone) {
    const fs::path dev = dir_.path() / "ttyMISSING";
    make(dev, 60s);
    std::optional<std::string> error;
    std::string done_with = "not called";
    on_io([&] {
        error = homing_->start([&](const std::string& e) { done_with = e; });
        EXPECT_FALSE(homing_->active());
        EXPECT_EQ(homing_->progress().result, "failed");
        EXPECT_FALSE(homing_->progress().wait_until.has_value());  // no 60 s wait
        EXPECT_EQ(homing_->progress().error, done_with);
    });
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(*error, done_with);
    EXPECT_NE(error->find("step 1/5"), std::string::npos) << *error;
    EXPECT_NE(error->find(dev.string()), std::string::npos) << *error;
    EXPECT_NE(error->find("'r' not sent"), std::string::npos) << *error;
    EXPECT_EQ(link_->commands_dropped(), 1u);
}

TEST_F(HomingFixture, APortThatClosesDuringTheWaitFailsTheStepAfterIt) {
    const fs::path dev = dir_.path() / "ttySIM";
    auto sim = test::Process::spawn({test::bin_path("firegimbal-sim"), "--link", dev.string()},
                                    dir_.path() / "sim.log");
    ASSERT_TRUE(test::wait_until([&] { return fs::is_symlink(dev); }, kTimeout));
    make(dev, 1500ms);
    std::promise<std::string> done;
    on_io([&] {
        ASSERT_TRUE(link_->is_open());
        EXPECT_FALSE(homing_->start([&](const std::string& e) { done.set_value(e); }));
        EXPECT_TRUE(homing_->progress().wait_until.has_value());  // r, e, q sent
    });
    sim.signal(SIGKILL);  // the controller goes away during the wait after q
    // The dangling link's /dev/pts number may be handed to another pty at once (other
    // tests run in parallel): remove it, so the port stays closed, as after an unplug.
    fs::remove(dev);
    auto result = done.get_future();
    ASSERT_EQ(result.wait_for(kTimeout), std::future_status::ready);
    const std::string error = result.get();
    EXPECT_NE(error.find("step 4/5"), std::string::npos) << error;
    EXPECT_NE(error.find("'y' not sent"), std::string::npos) << error;
    on_io([&] { EXPECT_EQ(homing_->progress().result, "failed"); });
}

}  // namespace
}  // namespace fg
