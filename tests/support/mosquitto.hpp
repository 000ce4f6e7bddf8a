#pragma once
// Test support: a real mosquitto broker on a free 127.0.0.1 port.
//
//   fg::test::Mosquitto broker;       // picks the port, writes the config
//   broker.start();                   // returns once the port accepts
//   ... connect to broker.uri() ...
//   broker.stop();  broker.start();   // a restart keeps the SAME port
//
// Anonymous access, no persistence (a restart forgets retained messages and
// sessions) unless Options says otherwise. The broker's log is log_path().
// extra_config lines follow the listener line, so TLS settings (cafile,
// certfile, keyfile) given there apply to the listener.

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/process.hpp"

namespace fg::test {

class Mosquitto {
  public:
    struct Options {
        bool persistence = false;     ///< keep retained messages/sessions across restarts
        bool allow_anonymous = true;  ///< false: clients must log in (add a password_file line)
        std::vector<std::string> extra_config;  ///< appended verbatim, one line each
    };

    Mosquitto();
    explicit Mosquitto(Options options);
    ~Mosquitto();
    Mosquitto(const Mosquitto&) = delete;
    Mosquitto& operator=(const Mosquitto&) = delete;

    /// Starts the broker; throws (with the log's tail) unless it accepts within `timeout`.
    void start(std::chrono::milliseconds timeout = std::chrono::seconds(10));
    /// SIGTERM and wait: clients see their connection close.
    void stop();
    /// SIGKILL and wait: no clean shutdown at all.
    void kill();
    /// SIGSTOP / SIGCONT: the broker freezes, TCP connections stay open.
    void pause();
    void resume();
    /// SIGHUP: the broker re-reads its config and password file; mosquitto 2 then
    /// disconnects every client whose login the new file no longer accepts.
    void reload();
    bool running();

    /// Adds (or replaces) user's password in a mosquitto password file (mosquitto_passwd).
    static void add_password(const std::filesystem::path& file, const std::string& user,
                             const std::string& password);

    int port() const { return port_; }
    /// tcp://127.0.0.1:<port>
    std::string uri() const;
    std::filesystem::path log_path() const { return dir_.path() / "mosquitto.log"; }

  private:
    void write_config() const;
    void end(int sig);

    Options options_;
    TempDir dir_{"fg-mosquitto"};
    int port_;
    Process process_;
    bool paused_ = false;
};

}  // namespace fg::test
