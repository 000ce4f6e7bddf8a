// The daemon's threads carry their role in their name (io/thread_name.hpp), so `top -H`,
// perf and fg-bench-table can split a tower's CPU by thread: fg-encode-N, fg-cam-<camera>;
// and the encoder workers run as bulk threads (io/thread_priority.hpp).
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/rendered_scene.hpp"
#include "io/camera/sim_camera.hpp"
#include "io/encoder_pool.hpp"
#include "io/thread_name.hpp"
#include "io/thread_priority.hpp"
#include "tests/support/process.hpp"
#include "tests/support/realtime.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;

// Every thread of this process: its id and name, from /proc/self/task/*/comm.
std::vector<std::pair<pid_t, std::string>> tasks() {
    std::vector<std::pair<pid_t, std::string>> out;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::string name;
        std::getline(std::ifstream(task.path() / "comm"), name);
        out.emplace_back(std::stoi(task.path().filename().string()), name);
    }
    return out;
}

std::set<std::string> thread_names() {
    std::set<std::string> out;
    for (const auto& [tid, name] : tasks())
        out.insert(name);
    return out;
}

// The ids of the two encoder workers, fg-encode-0 and fg-encode-1.
std::vector<pid_t> encoder_workers() {
    std::vector<pid_t> out;
    for (const auto& [tid, name] : tasks())
        if (name == "fg-encode-0" || name == "fg-encode-1") out.push_back(tid);
    return out;
}

EncoderPoolSettings two_workers_in(const test::TempDir& dir) {
    EncoderPoolSettings s;
    s.root = dir.path();
    s.workers = 2;
    return s;
}

std::string own_name() {
    char buf[16] = {};
    ::pthread_getname_np(::pthread_self(), buf, sizeof buf);
    return buf;
}

TEST(ThreadNames, EachEncoderWorkerIsNamedByItsIndex) {
    test::TempDir dir("fg-thread-names");
    EncoderPool pool(two_workers_in(dir), {});
    EXPECT_TRUE(test::wait_until(
        [] {
            const auto names = thread_names();
            return names.contains("fg-encode-0") && names.contains("fg-encode-1");
        },
        10s));
    pool.shutdown();
}

TEST(ThreadPriority, EncoderWorkersAreBatchThreadsNicerThanTheRestOfTheProcess) {
    test::TempDir dir("fg-thread-priority");
    EncoderPool pool(two_workers_in(dir), {});
    // A worker names itself, then takes SCHED_BATCH, then its nice value: wait until both
    // have done all three (a CI run under ASan looked between the last two).
    const int own_nice = ::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()));
    const auto bulk = [own_nice](pid_t tid) {
        return ::sched_getscheduler(tid) == SCHED_BATCH &&
               ::getpriority(PRIO_PROCESS, static_cast<id_t>(tid)) == own_nice + kBulkNice;
    };
    std::vector<pid_t> workers;
    EXPECT_TRUE(test::wait_until(
        [&] {
            workers = encoder_workers();
            return workers.size() == 2 && bulk(workers[0]) && bulk(workers[1]);
        },
        10s))
        << "the workers are not SCHED_BATCH at nice " << own_nice + kBulkNice;
    EXPECT_EQ(::sched_getscheduler(::gettid()), SCHED_OTHER) << "only the workers change";
    pool.shutdown();
}

TEST(ThreadNames, ASimulatedCamerasThreadIsNamedAfterItsCamera) {
    SimCameraSettings s;
    s.name = "SWIR";
    s.format = PixelFormat::Mono8;
    s.width = 16;
    s.height = 8;
    s.scene = std::make_shared<RenderedScene>(SceneParams{});
    SimCamera camera(s, [] { return 0.0; });
    std::mutex m;
    std::condition_variable cv;
    std::string seen;
    // Threads: the camera's own, which reports it is online as soon as it runs.
    std::string first;
    camera.start({{},
                  [&](bool, const std::string&) {
                      const std::lock_guard lock(m);
                      seen = own_name();
                      cv.notify_all();
                  },
                  {},
                  [&] {
                      const std::lock_guard lock(m);
                      if (seen.empty()) first = own_name();
                  }});
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return !seen.empty(); }));
    EXPECT_EQ(seen, "fg-cam-SWIR");
    // The thread-start handler ran on the camera's thread, before anything was reported.
    EXPECT_EQ(first, "fg-cam-SWIR");
}

TEST(ThreadPriority, ACaptureThreadIsFifoAndTheThreadsItStartsBeginAtNormalPriority) {
    if (!test::may_be_realtime())
        GTEST_SKIP() << "not root and RLIMIT_RTPRIO 0: the kernel refuses";
    std::optional<std::string> refused{"not run"};
    int policy = -1;
    int priority = -1;
    int child_policy = -1;
    std::thread([&] {
        refused = make_this_thread_capture(3);
        sched_param p{};
        ::pthread_getschedparam(::pthread_self(), &policy, &p);
        priority = p.sched_priority;
        std::thread([&] { child_policy = ::sched_getscheduler(0); }).join();
    }).join();
    ASSERT_FALSE(refused) << *refused;
    EXPECT_EQ(policy, SCHED_FIFO | SCHED_RESET_ON_FORK);
    EXPECT_EQ(priority, 3);
    EXPECT_EQ(child_policy, SCHED_OTHER) << "a thread it starts must not inherit SCHED_FIFO";
    EXPECT_EQ(::sched_getscheduler(0), SCHED_OTHER) << "only the calling thread changes";
}

TEST(ThreadPriority, PriorityZeroLeavesTheThreadAsItIs) {
    int policy = -1;
    std::optional<std::string> refused{"not run"};
    std::thread([&] {
        refused = make_this_thread_capture(0);
        policy = ::sched_getscheduler(0);
    }).join();
    EXPECT_FALSE(refused);
    EXPECT_EQ(policy, SCHED_OTHER);
}

TEST(ThreadPriority, ARefusalIsReturnedWithTheReasonAndChangesNothing) {
    // Priority 100 is outside SCHED_FIFO's 1 to 99: the kernel refuses it whoever asks.
    int policy = -1;
    std::optional<std::string> refused;
    std::thread([&] {
        refused = make_this_thread_capture(100);
        policy = ::sched_getscheduler(0);
    }).join();
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("SCHED_FIFO 100"), std::string::npos) << *refused;
    EXPECT_EQ(policy, SCHED_OTHER);
}

TEST(ThreadNames, ANameLongerThanTheKernelKeepsIsCutAt15Bytes) {
    std::string seen;
    std::thread([&] {
        name_this_thread("fg-cam-a-very-long-camera-name");
        seen = own_name();
    }).join();
    EXPECT_EQ(seen, "fg-cam-a-very-l");
}

}  // namespace
}  // namespace fg
