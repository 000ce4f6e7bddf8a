#include "tests/support/mosquitto.hpp"

#include <pwd.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace fg::test {

namespace {

constexpr const char* kMosquitto = "/usr/sbin/mosquitto";

// mosquitto started as root drops to user `mosquitto`, which cannot write our
// 0700 temp folder: tell it to stay the user we are.
std::string current_user() {
    const passwd* pw = ::getpwuid(::getuid());
    return pw != nullptr ? pw->pw_name : "root";
}

std::string log_tail(const std::filesystem::path& log) {
    const std::string text = read_file(log);
    return text.size() > 2000 ? text.substr(text.size() - 2000) : text;
}

// The state letter of /proc/<pid>/stat ("R", "S", "T" = stopped, ...).
char process_state(pid_t pid) {
    const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
    const auto paren = stat.rfind(')');
    return paren != std::string::npos && paren + 2 < stat.size() ? stat[paren + 2] : '?';
}

}  // namespace

Mosquitto::Mosquitto() : Mosquitto(Options{}) {}

Mosquitto::Mosquitto(Options options) : options_(std::move(options)), port_(free_tcp_port()) {
    write_config();
}

Mosquitto::~Mosquitto() {
    if (paused_) resume();
    if (process_.running()) end(SIGKILL);
}

void Mosquitto::write_config() const {
    std::ofstream conf(dir_.path() / "mosquitto.conf");
    conf << "listener " << port_ << " 127.0.0.1\n"
         << "allow_anonymous " << (options_.allow_anonymous ? "true" : "false") << "\n"
         << "user " << current_user() << "\n"
         << "log_dest stdout\n"
         << "log_type error\nlog_type warning\nlog_type notice\nlog_type information\n"
         << "connection_messages true\n";
    if (options_.persistence) {
        conf << "persistence true\n"
             << "persistence_location " << dir_.path().string() << "/\n";
    } else {
        conf << "persistence false\n";
    }
    for (const auto& line : options_.extra_config)
        conf << line << "\n";
}

void Mosquitto::start(std::chrono::milliseconds timeout) {
    if (process_.running()) throw std::logic_error("Mosquitto::start: already running");
    const std::string conf = (dir_.path() / "mosquitto.conf").string();
    process_ = Process::spawn({kMosquitto, "-c", conf}, log_path());
    paused_ = false;
    // A listening port has no event to wait on: poll it (process.hpp's wait_until).
    const bool ready =
        wait_until([&] { return !process_.running() || tcp_port_open(port_); }, timeout);
    if (!ready || !process_.running()) {
        throw std::runtime_error("mosquitto did not start on port " + std::to_string(port_) +
                                 "; log:\n" + log_tail(log_path()));
    }
}

void Mosquitto::end(int sig) {
    process_.signal(sig);
    if (!process_.wait_exit(std::chrono::seconds(10))) {
        process_.signal(SIGKILL);
        process_.wait_exit(std::chrono::seconds(10));
    }
}

void Mosquitto::stop() {
    if (paused_) resume();
    end(SIGTERM);
}

void Mosquitto::kill() {
    end(SIGKILL);
    paused_ = false;
}

void Mosquitto::pause() {
    process_.signal(SIGSTOP);
    paused_ = true;
    // kill() returns before the broker has actually stopped: wait for state T,
    // so nothing sent after pause() returns is still answered.
    wait_until([&] { return process_state(process_.pid()) == 'T'; }, std::chrono::seconds(5));
}

void Mosquitto::resume() {
    process_.signal(SIGCONT);
    paused_ = false;
}

void Mosquitto::reload() {
    process_.signal(SIGHUP);
}

bool Mosquitto::running() {
    return process_.running();
}

void Mosquitto::add_password(const std::filesystem::path& file, const std::string& user,
                             const std::string& password) {
    std::vector<std::string> argv = {"/usr/bin/mosquitto_passwd", "-b"};
    if (!std::filesystem::exists(file)) argv.push_back("-c");
    argv.insert(argv.end(), {file.string(), user, password});
    const auto log = file.string() + ".log";
    auto p = Process::spawn(argv, log);
    if (p.wait_exit(std::chrono::seconds(10)) != 0) {
        throw std::runtime_error("mosquitto_passwd failed: " + read_file(log));
    }
}

std::string Mosquitto::uri() const {
    return "tcp://127.0.0.1:" + std::to_string(port_);
}

}  // namespace fg::test
