#include "tests/support/tower_under_test.hpp"

#include <algorithm>
#include <csignal>
#include <utility>

namespace fg::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::set<std::string> saved_files(const std::filesystem::path& root) {
    namespace fs = std::filesystem;
    std::set<std::string> files;
    std::error_code ec;
    for (fs::directory_iterator cam(root, ec), end; !ec && cam != end; cam.increment(ec)) {
        const std::string camera = cam->path().filename().string();
        if (!cam->is_directory() || camera.starts_with(".") || camera == "panorama") continue;
        std::error_code ec2;
        for (fs::directory_iterator f(cam->path(), ec2); !ec2 && f != end; f.increment(ec2)) {
            const std::string name = f->path().filename().string();
            if (f->path().extension() == ".jxl" && !name.starts_with("."))
                files.insert(camera + "/" + name);
        }
    }
    return files;
}

std::string topic(const std::string& leaf) {
    return "GGS/FWT/T01/" + leaf;
}

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TowerUnderTest::TowerUnderTest(fs::path dir) : dir_(std::move(dir)) {}

std::string TowerUnderTest::log() const {
    return fs::exists(log_path()) ? read_file(log_path()) : std::string();
}

bool TowerUnderTest::log_shows(const std::string& text, std::size_t times,
                               std::chrono::milliseconds timeout) const {
    return wait_until([&] { return count_of(log(), text) >= times; }, timeout);
}

Process& TowerUnderTest::start(const Launch& launch) {
    write_file(config_path(), config_.ini());
    std::vector<std::string> argv = {bin_path("firegimbal")};
    if (launch.sim) argv.push_back("--sim");
    argv.insert(argv.end(), {"-c", config_path().string()});
    if (launch.debug) argv.insert(argv.end(), {"--log-level", "debug"});
    argv.insert(argv.end(), launch.args.begin(), launch.args.end());
    process_ = launch.stdio ? Process::spawn_with_stdio(argv, *launch.stdio, log_path())
                            : Process::spawn(argv, log_path());
    return process_;
}

void TowerUnderTest::stop() {
    process_.signal(SIGTERM);
    EXPECT_EQ(process_.wait_exit(20s), 0) << log();
}

std::optional<Json> json_of(const Received& r) {
    auto j = Json::parse(r.payload, nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    return j;
}

std::optional<Json> wait_json(MqttProbe& probe, const std::string& leaf, const JsonPred& pred,
                              std::chrono::milliseconds timeout) {
    const std::string t = topic(leaf);
    auto m = probe.wait_for(
        [&](const Received& r) {
            if (r.topic != t) return false;
            const auto j = json_of(r);
            return j && pred(*j);
        },
        timeout);
    return m ? json_of(*m) : std::nullopt;
}

std::optional<Json> wait_status(MqttProbe& probe, const JsonPred& pred,
                                std::chrono::milliseconds timeout) {
    return wait_json(probe, "Status", pred, timeout);
}

std::optional<Json> wait_event(MqttProbe& probe, const JsonPred& pred,
                               std::chrono::milliseconds timeout) {
    return wait_json(probe, "CamEvent", pred, timeout);
}

std::vector<Json> events(const MqttProbe& probe) {
    std::vector<Json> v;
    for (const auto& r : probe.messages())
        if (r.topic == topic("CamEvent")) v.push_back(Json::parse(r.payload));
    return v;
}

bool pause_and_drain(MqttProbe& probe, const std::string& tower,
                     std::chrono::milliseconds timeout) {
    const std::string prefix = "GGS/FWT/" + tower + "/";
    const auto drained = [&](const Received& r) {
        if (r.topic != prefix + "Status") return false;
        const auto j = json_of(r);
        return j && j->at("mode") == "pause" && j->at("encoder_backlog") == 0 &&
               j->at("outbox_depth") == 0 && j->at("image_backlog") == 0;
    };
    // Sent again, with a fresh id, while no drained Status comes: a station that sees no
    // answer resends (docs/mqtt-api.md, CommandAck). Once, under TSan, a pause sent
    // right after a broker restart never reached the tower.
    const auto until = std::chrono::steady_clock::now() + timeout;
    for (int n = 1; std::chrono::steady_clock::now() < until; ++n) {
        probe.publish(prefix + "Command",
                      R"({"cmd":"pause","id":"drain-)" + std::to_string(n) + "\"}");
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            until - std::chrono::steady_clock::now());
        if (probe.wait_for(drained,
                           std::min<std::chrono::milliseconds>(left, std::chrono::seconds(10))))
            return true;
    }
    return false;
}

bool wait_online(MqttProbe& probe, std::chrono::milliseconds timeout) {
    return probe.wait_for(MqttProbe::message_is(topic("Availability"), "online"), timeout)
        .has_value();
}

std::optional<Received> send_command(MqttProbe& probe, const std::string& payload, bool retain,
                                     std::chrono::milliseconds timeout) {
    probe.clear();
    probe.publish(topic("Command"), payload, 1, retain);
    return probe.wait_for(MqttProbe::on_topic(topic("CommandAck")), timeout);
}

TowerTest::TowerTest(const Options& options)
    : options_(options), dir_(options.dir_prefix), broker_(options.broker) {}

void TowerTest::SetUp() {
    broker_.start();
    if (options_.connect_probe) connect_probe();
    tower_.config() = TowerConfig::simulated(tower_.storage(), broker_.uri());
}

void TowerTest::connect_probe() {
    probe_.connect(broker_.uri());
    probe_.subscribe(topic("#"));
}

Json TowerTest::fresh_status() {
    probe_.clear();
    auto s = wait_status(probe_, [](const Json&) { return true; });
    if (!s) ADD_FAILURE() << "no Status\n" << tower_.log();
    return s.value_or(Json::object());
}

}  // namespace fg::test
