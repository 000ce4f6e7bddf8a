// The daemon's threads carry their role in their name (io/thread_name.hpp), so `top -H`,
// perf and fg-bench-table can split a tower's CPU by thread: fg-encode-N, fg-cam-<camera>.
#include <gtest/gtest.h>
#include <pthread.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "app/rendered_scene.hpp"
#include "io/camera/sim_camera.hpp"
#include "io/encoder_pool.hpp"
#include "io/thread_name.hpp"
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
