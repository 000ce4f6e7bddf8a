// firegimbal-ingest: the station's archiver of the images towers send in chunks
// (docs/ingest.md). Exit codes (sysexits.h): 0 after SIGTERM/SIGINT, 64 (EX_USAGE) for
// a bad flag, 78 (EX_CONFIG) for a bad ingest.ini, 75 (EX_TEMPFAIL) when another process
// runs with the same client id on this archive, 70 (EX_SOFTWARE) for a bug.
//
// Threads: main (connects, then waits for a signal), the scan thread (the staging
// area's periodic scan and the metrics file), Paho's (the message callback).

#include <signal.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <sysexits.h>

#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <thread>

#include "ingest_client.hpp"
#include "ingest_config.hpp"
#include "ingest_metrics.hpp"
#include "ingest_worker.hpp"
#include "io/instance_lock.hpp"
#include "io/metrics_textfile.hpp"

namespace {

using namespace fg::ingest;
using namespace std::chrono_literals;

fg::UnixMs now_ms() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

/// The scan thread: every scan_interval a scan, every metrics interval the textfile.
class Scanner {
  public:
    Scanner(const Settings& s, IngestWorker& worker, Counters& counters)
        : s_(s), worker_(worker), counters_(counters), thread_([this] { run(); }) {}
    ~Scanner() {
        {
            std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        thread_.join();
        write_metrics();  // the last counts, after the last message
    }

  private:
    void run() {
        auto next_metrics = fg::Clock::now();
        std::unique_lock lock(mutex_);
        while (!stop_) {
            lock.unlock();
            worker_.scan(now_ms());
            if (fg::Clock::now() >= next_metrics) {
                write_metrics();
                next_metrics = fg::Clock::now() + s_.metrics_interval;
            }
            lock.lock();
            wake_.wait_for(lock, s_.scan_interval, [this] { return stop_; });
        }
    }
    void write_metrics() {
        if (s_.metrics_textfile.empty()) return;
        const auto err = fg::write_metrics_textfile(
            s_.metrics_textfile, prometheus_text(counters_.snapshot(), s_.client_id));
        if (!err.empty()) spdlog::warn("{}", err);
    }

    const Settings& s_;
    IngestWorker& worker_;
    Counters& counters_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false;
    std::thread thread_;
};

/// Waits for SIGTERM/SIGINT at most `timeout`; true when one came.
bool wait_signal(const sigset_t& set, std::chrono::milliseconds timeout) {
    const timespec ts{static_cast<time_t>(timeout.count() / 1000),
                      static_cast<long>(timeout.count() % 1000) * 1'000'000};
    return ::sigtimedwait(&set, nullptr, &ts) > 0;
}

int run(const Settings& s) {
    // Blocked before any thread starts, so every thread inherits the mask and only
    // sigtimedwait below receives them.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);

    const auto lock_dir = s.archive / std::string(fg::ingest::kStagingDir) /
                          std::string(fg::ingest::kClientsDir) / s.client_id;
    std::filesystem::create_directories(lock_dir);
    const fg::InstanceLock lock(lock_dir);

    Counters counters;
    IngestWorker* worker_ptr = nullptr;
    IngestClient client(s, [&worker_ptr](const std::string& topic, std::string_view payload) {
        worker_ptr->on_message(topic, payload, now_ms());
    });
    IngestWorker worker(s, client, counters);
    worker_ptr = &worker;
    spdlog::info("firegimbal-ingest: archive {}, client id {}{}", s.archive.string(), s.client_id,
                 s.group.empty() ? "" : ", group " + s.group);
    {
        Scanner scanner(s, worker, counters);
        auto backoff = 1000ms;
        bool stop = false;
        while (!stop) {
            const std::string err = client.connect_once(10s);
            if (err.empty()) break;
            spdlog::warn("MQTT: cannot connect to {}: {}; retrying in {} ms", s.uris.front(), err,
                         backoff.count());
            stop = wait_signal(set, backoff);
            backoff = std::min(backoff * 2, std::chrono::milliseconds(30s));
        }
        while (!stop)
            stop = wait_signal(set, 3600s);
        spdlog::info("firegimbal-ingest: stopping");
        client.stop(5s);
        worker.wait_idle();  // the message in hand is staged before we go
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    spdlog::set_default_logger(spdlog::stderr_logger_mt("ingest"));
    spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
    try {
        const Cli cli = parse_cli(argc, argv);
        if (cli.help) {
            std::cout << cli.help_text;
            return 0;
        }
        spdlog::set_level(spdlog::level::from_str(cli.settings.log_level));
        return run(cli.settings);
    } catch (const IngestError& e) {
        std::cerr << "firegimbal-ingest: " << e.what() << "\n";
        return e.code();
    } catch (const fg::InstanceBusy& e) {
        std::cerr << "firegimbal-ingest: " << e.what()
                  << " (give each worker its own --client-id)\n";
        return EX_TEMPFAIL;
    } catch (const std::exception& e) {
        std::cerr << "firegimbal-ingest: " << e.what() << "\n";
        return EX_SOFTWARE;
    }
}
