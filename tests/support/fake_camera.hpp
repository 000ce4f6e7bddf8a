#pragma once
// Test support: one `arv-fake-gv-camera-0.8` process serving a GigE Vision
// camera on its own loopback address (the control port 3956 is fixed, so one
// address per camera). Only inside a private network namespace
// (net_namespace.hpp).

#include <chrono>
#include <filesystem>
#include <string>

#include "tests/support/process.hpp"

namespace fg::test {

/// The project's GenICam file: the stock fake with a 2464x2056 sensor, offering
/// Mono8, RGB8, BayerRG8 and Mono16 (assets/genicam/fake-2464x2056.xml).
std::filesystem::path project_genicam();

/// Whether a UDP socket is bound to address:port (asks `ss`).
bool udp_listening(const std::string& address, int port);

class FakeCamera {
  public:
    /// `genicam` empty: the stock fake (2048x2048, every 8-bit Bayer format).
    FakeCamera(std::string address, std::string serial, std::filesystem::path genicam,
               std::filesystem::path log_file);
    ~FakeCamera() = default;
    FakeCamera(FakeCamera&&) = default;

    /// From the next start(): the camera drops this many of every thousand stream
    /// packets (the fake's -r option), so frames arrive incomplete or not at all.
    void lose_packets(int per_thousand) { lost_per_thousand_ = per_thousand; }
    /// Starts the process and waits until its control port is bound (throws after 10 s).
    void start();
    /// SIGKILL and reap: the camera stops answering at once, like a pulled cable.
    void kill();
    /// Sends `sig` (SIGSTOP: the camera freezes mid-whatever, answering nothing).
    void signal(int sig) { process_.signal(sig); }
    const std::string& address() const { return address_; }
    const std::string& serial() const { return serial_; }

  private:
    std::string address_;
    std::string serial_;
    std::filesystem::path genicam_;
    std::filesystem::path log_;
    int lost_per_thousand_ = 0;
    Process process_;
};

}  // namespace fg::test
