#pragma once
// Test support: an io_context running on a thread of its own, for integration
// tests of io adapters that must be called on their io thread.
//
//   IoThread io;
//   SerialLink link(io.io(), settings, handlers);   // handlers run on io's thread
//   io.run([&] { link.start(); });                  // on the io thread, waited for
//
// run() waits (at most `timeout`) for f to finish there and returns its result
// (rethrowing what it threw); a timeout throws std::runtime_error. stop() (or
// the destructor) lets the thread finish the handler it runs and joins it.

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <chrono>
#include <future>
#include <memory>
#include <stdexcept>
#include <thread>

namespace fg::test {

class IoThread {
  public:
    IoThread() : guard_(boost::asio::make_work_guard(io_)), thread_([this] { io_.run(); }) {}
    ~IoThread() { stop(); }
    IoThread(const IoThread&) = delete;
    IoThread& operator=(const IoThread&) = delete;

    boost::asio::io_context& io() { return io_; }

    template <typename F>
    auto run(F f, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
        using R = decltype(f());
        auto task = std::make_shared<std::packaged_task<R()>>(std::move(f));
        auto result = task->get_future();
        boost::asio::post(io_, [task] { (*task)(); });
        if (result.wait_for(timeout) != std::future_status::ready)
            throw std::runtime_error("IoThread::run: the io thread did not run it in time");
        return result.get();
    }

    void stop() {
        if (!thread_.joinable()) return;
        guard_.reset();
        io_.stop();
        thread_.join();
    }

  private:
    boost::asio::io_context io_;
    boost::asio::executor_work_guard<boost::asio::io_context::executor_type> guard_;
    std::thread thread_;
};

}  // namespace fg::test
