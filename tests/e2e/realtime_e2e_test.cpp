// The real `firegimbal --sim`: its capture path (the control loop and each camera's thread)
// runs at SCHED_FIFO [capture] realtime_priority, and nothing else does: the encoder
// workers stay bulk threads, Paho's threads normal ones (io/thread_priority.hpp).
// Real-time scheduling needs CAP_SYS_NICE or RLIMIT_RTPRIO: CI runs these as root.

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "tests/support/realtime.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

struct Scheduling {
    pid_t tid = 0;
    int policy = -1;  ///< without SCHED_RESET_ON_FORK
    int priority = -1;
};

// Every thread of `pid` by name, with its policy. Unnamed threads carry the process's
// name, like the main thread (the control loop): TSan's own thread, for one.
std::multimap<std::string, Scheduling> threads_of(pid_t pid) {
    std::multimap<std::string, Scheduling> out;
    std::error_code ec;
    const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
    for (const auto& task : std::filesystem::directory_iterator(tasks, ec)) {
        const pid_t tid = std::stoi(task.path().filename().string());
        std::string name;
        std::getline(std::ifstream(task.path() / "comm"), name);
        Scheduling s;
        s.tid = tid;
        s.policy = ::sched_getscheduler(tid) & ~SCHED_RESET_ON_FORK;
        sched_param p{};
        if (::sched_getparam(tid, &p) == 0) s.priority = p.sched_priority;
        out.emplace(name, s);
    }
    return out;
}

class RealtimeE2E : public TowerTest {
  protected:
    void SetUp() override {
        TowerTest::SetUp();
        tower_.config().cameras({"RGB", "NIR"}, 64, 48);
    }
    pid_t pid() { return tower_.process().pid(); }
    // Starts the tower and waits for a CamEvent of each camera: every thread has started.
    std::multimap<std::string, Scheduling> started_threads() {
        tower_.start();
        bool rgb = false;
        bool nir = false;
        EXPECT_TRUE(wait_event(probe_, [&](const Json& e) {
            rgb = rgb || e.at("camera") == "RGB";
            nir = nir || e.at("camera") == "NIR";
            return rgb && nir;
        })) << tower_.log();
        return threads_of(pid());
    }
};

TEST_F(RealtimeE2E, TheControlLoopAndTheCamerasAreFifoAndNoOtherThreadIs) {
    if (!may_be_realtime()) GTEST_SKIP() << "not root and RLIMIT_RTPRIO 0: the kernel refuses";
    tower_.config().set("capture", "realtime_priority", 7LL);
    const auto threads = started_threads();
    ASSERT_TRUE(tower_.log_shows("control loop and cameras at SCHED_FIFO priority 7"))
        << tower_.log();
    std::size_t fifo = 0;
    std::size_t encoders = 0;
    for (const auto& [name, s] : threads) {
        const bool capture = s.tid == pid() || name.starts_with("fg-cam-");
        if (capture) {
            EXPECT_EQ(s.policy, SCHED_FIFO) << name;
            EXPECT_EQ(s.priority, 7) << name;
            ++fifo;
        } else {
            EXPECT_NE(s.policy, SCHED_FIFO) << name << " must not inherit the capture priority";
        }
        if (name.starts_with("fg-encode-")) {
            EXPECT_EQ(s.policy, SCHED_BATCH) << name;
            ++encoders;
        }
    }
    EXPECT_EQ(fifo, 3u) << "the control loop and two camera threads";
    EXPECT_GE(encoders, 1u);
    EXPECT_GE(threads.count("MQTTAsync_send") + threads.count("MQTTAsync_rcv"), 1u)
        << "Paho's threads, started by the control loop, were not seen";
}

TEST_F(RealtimeE2E, PriorityZeroLeavesEveryThreadAtNormalPriority) {
    tower_.config().set("capture", "realtime_priority", 0LL);
    const auto threads = started_threads();
    for (const auto& [name, s] : threads)
        EXPECT_NE(s.policy, SCHED_FIFO) << name;
    EXPECT_EQ(count_of(tower_.log(), "capture threads:"), 0u) << tower_.log();
}

}  // namespace
}  // namespace fg::test
