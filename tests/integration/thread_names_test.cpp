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
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app/rendered_scene.hpp"
#include "io/camera/sim_camera.hpp"
#include "io/encoder_pool.hpp"
#include "io/thread_name.hpp"
#include "io/thread_priority.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;

// Every thread name of this process, from /proc/self/task/*/comm.
std::set<std::string> thread_names() {
    std::set<std::string> out;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::string name;
        std::getline(std::ifstream(task.path() / "comm"), name);
        out.insert(name);
    }
    return out;
}

// The thread ids of this process whose name is `name`.
std::vector<pid_t> threads_named(const std::string& name) {
    std::vector<pid_t> out;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::string comm;
        std::getline(std::ifstream(task.path() / "comm"), comm);
        if (comm == name) out.push_back(std::stoi(task.path().filename().string()));
    }
    return out;
}

std::string own_name() {
    char buf[16] = {};
    ::pthread_getname_np(::pthread_self(), buf, sizeof buf);
    return buf;
}

TEST(ThreadNames, EachEncoderWorkerIsNamedByItsIndex) {
    test::TempDir dir("fg-thread-names");
    EncoderPoolSettings s;
    s.root = dir.path();
    s.workers = 2;
    EncoderPool pool(s, {});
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
    EncoderPoolSettings s;
    s.root = dir.path();
    s.workers = 2;
    EncoderPool pool(s, {});
    std::vector<pid_t> workers;
    // A worker is named before it lowers itself: wait for both to be both.
    const auto lowered = [&](pid_t tid) { return ::sched_getscheduler(tid) == SCHED_BATCH; };
    ASSERT_TRUE(test::wait_until(
        [&] {
            workers = threads_named("fg-encode-0");
            const auto second = threads_named("fg-encode-1");
            workers.insert(workers.end(), second.begin(), second.end());
            return workers.size() == 2 && lowered(workers[0]) && lowered(workers[1]);
        },
        10s))
        << "the workers are not SCHED_BATCH";
    const int own_nice = ::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()));
    for (pid_t tid : workers)
        EXPECT_EQ(::getpriority(PRIO_PROCESS, static_cast<id_t>(tid)), own_nice + kBulkNice);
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
    camera.start({{},
                  [&](bool, const std::string&) {
                      const std::lock_guard lock(m);
                      seen = own_name();
                      cv.notify_all();
                  },
                  {}});
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return !seen.empty(); }));
    EXPECT_EQ(seen, "fg-cam-SWIR");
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
