// The simulator's `unplug on|off` (sim/sim_controller.hpp) against the daemon's real
// SerialLink: the serial device really goes (the link deleted, the client's descriptor
// hung up) and comes back as a new pty at the same link, which SerialLink reopens by
// itself; telemetry and commands flow again. Each on an io thread of its own, as the
// in-process --sim runs them (app/sim_tower).

#include <gtest/gtest.h>

#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>

#include "io/serial_link.hpp"
#include "sim/sim_controller.hpp"
#include "tests/support/io_thread.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

/// What the link and the simulator reported, waited on by the test thread.
struct Seen {
    std::mutex m;
    std::condition_variable cv;
    std::vector<std::pair<bool, std::string>> states;
    std::size_t lines = 0;
    std::vector<std::string> commands;

    template <class Pred>
    bool wait(Pred pred) {
        std::unique_lock lk(m);
        return cv.wait_for(lk, 10s, [&] { return pred(); });
    }
    void note(const std::function<void()>& f) {
        std::lock_guard lk(m);
        f();
        cv.notify_all();
    }
};

bool link_gone(const fs::path& p) {
    std::error_code ec;
    return fs::symlink_status(p, ec).type() == fs::file_type::not_found;
}

class SimUnplug : public ::testing::Test {
  protected:
    void start(const std::string& link) {
        Config::Sim physics;
        physics.telemetry_hz = 100;
        sim_ = sim_io_.run([&] {
            auto s = std::make_unique<SimController>(sim_io_.io(), physics, 1, link);
            s->set_on_command([this](const std::string& l) {
                // The simulator's io thread.
                seen_.note([&] { seen_.commands.push_back(l); });
            });
            s->start();
            return s;
        });
    }
    void open_link() {
        SerialSettings s;
        s.device = sim_->device_path();
        s.reopen_min = 20ms;
        s.reopen_max = 200ms;
        link_ = std::make_unique<SerialLink>(
            link_io_.io(), s,
            SerialLink::Handlers{[this](std::string_view) { seen_.note([&] { ++seen_.lines; }); },
                                 [this](bool o, const std::string& r) {
                                     seen_.note([&] { seen_.states.emplace_back(o, r); });
                                 },
                                 {}});
        link_io_.run([this] { link_->start(); });
    }
    std::optional<std::string> control(const std::string& line) {
        return sim_io_.run([&] { return sim_->control(line); });
    }
    void TearDown() override {
        if (link_) link_io_.run([this] { link_->stop(); });
        link_io_.stop();
        link_.reset();
        if (sim_) sim_io_.run([this] { sim_.reset(); });
    }

    test::TempDir dir_{"fg-sim-unplug"};
    test::IoThread sim_io_;
    test::IoThread link_io_;
    std::unique_ptr<SimController> sim_;
    std::unique_ptr<SerialLink> link_;
    Seen seen_;
};

TEST_F(SimUnplug, UnplugRemovesTheDeviceAndItsLinkAndTheLinkReopensTheRecreatedOneByItself) {
    const fs::path tty = dir_.path() / "tty";
    start(tty.string());
    open_link();
    ASSERT_TRUE(seen_.wait([&] { return seen_.lines >= 5; })) << "no telemetry before";
    const fs::path before = fs::read_symlink(tty);

    ASSERT_EQ(control("unplug on"), std::nullopt);
    EXPECT_TRUE(sim_io_.run([&] { return sim_->unplugged(); }));
    EXPECT_TRUE(link_gone(tty)) << "the link must go with the device";
    ASSERT_TRUE(seen_.wait([&] { return seen_.states.size() >= 2 && !seen_.states.back().first; }))
        << "the client's descriptor was not hung up";
    // Its reopens now find no device at the path.
    ASSERT_TRUE(seen_.wait([&] {
        return !seen_.states.back().first &&
               seen_.states.back().second.find("No such file") != std::string::npos;
    })) << seen_.states.back().second;
    EXPECT_FALSE(link_io_.run([&] { return link_->is_open(); }));

    ASSERT_EQ(control("unplug off"), std::nullopt);
    ASSERT_TRUE(fs::is_symlink(tty));
    EXPECT_TRUE(fs::exists(tty)) << "the link points to the new pty";
    ASSERT_TRUE(seen_.wait([&] { return seen_.states.back().first; })) << "not reopened";
    EXPECT_EQ(link_io_.run([&] { return link_->reopen_count(); }), 1u);
    const std::size_t lines_at_reopen = [&] {
        std::lock_guard lk(seen_.m);
        return seen_.lines;
    }();
    EXPECT_TRUE(seen_.wait([&] { return seen_.lines >= lines_at_reopen + 5; }))
        << "no telemetry from the re-created device (it was " << before << ")";
    EXPECT_EQ(link_io_.run([&] { return link_->send("p"); }), std::nullopt);
    EXPECT_TRUE(seen_.wait([&] { return !seen_.commands.empty() && seen_.commands.back() == "p"; }))
        << "a command did not reach the re-created device";
}

TEST_F(SimUnplug, UnplugWithoutALinkIsRefusedNamingTheLinkAndTheDeviceStays) {
    start("");
    const std::string pts = sim_->device_path();
    const auto error = control("unplug on");
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("no link path"), std::string::npos) << *error;
    EXPECT_FALSE(sim_io_.run([&] { return sim_->unplugged(); }));
    EXPECT_TRUE(fs::exists(pts));
    open_link();
    EXPECT_TRUE(seen_.wait([&] { return seen_.lines >= 3; })) << "the pty must still talk";
}

}  // namespace
}  // namespace fg
