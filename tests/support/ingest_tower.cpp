#include "tests/support/ingest_tower.hpp"

#include <mqtt/async_client.h>
#include <signal.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "core/sha256.hpp"

namespace fg::test {

FakeTower::FakeTower(std::string tower, std::uint64_t chunk_bytes)
    : tower_(std::move(tower)), chunk_bytes_(chunk_bytes), responder_([this] { respond(); }) {}

FakeTower::~FakeTower() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    responder_.join();
    try {
        if (client_ && client_->is_connected())
            client_->disconnect()->wait_for(std::chrono::seconds(2));
    } catch (const mqtt::exception&) {
        // broker already gone
    }
}

void FakeTower::connect(const std::string& uri) {
    mqtt::create_options create(MQTTVERSION_3_1_1, 10000);
    client_ = std::make_unique<mqtt::async_client>(
        uri, "fake-tower-" + tower_ + "-" + std::to_string(::getpid()), create, nullptr);
    client_->set_message_callback(
        [this](mqtt::const_message_ptr m) { on_command(m->to_string()); });
    mqtt::connect_options opts;
    opts.set_clean_session(true);
    opts.set_max_inflight(1000);
    if (!client_->connect(opts)->wait_for(std::chrono::seconds(5)))
        throw std::runtime_error("FakeTower: no connection to " + uri);
    if (!client_->subscribe("GGS/FWT/" + tower_ + "/Command", 1)->wait_for(std::chrono::seconds(5)))
        throw std::runtime_error("FakeTower: subscribe not acknowledged");
}

ImageId FakeTower::add_file(const std::string& camera, UnixMs ms, std::size_t bytes) {
    const ImageId id{tower_, camera, ms};
    std::mt19937_64 rng(std::hash<std::string>{}(id.text()));
    std::string data(bytes, '\0');
    for (auto& c : data)
        c = static_cast<char>(rng());
    std::lock_guard lock(mutex_);
    files_[id.text()] = std::move(data);
    return id;
}

const std::string& FakeTower::bytes(const ImageId& id) const {
    std::lock_guard lock(mutex_);
    return files_.at(id.text());
}

std::vector<std::string> FakeTower::chunks(const ImageId& id) const {
    const std::string& data = bytes(id);
    ChunkHeader h;
    h.id = id.text();
    h.bytes = data.size();
    h.count = chunk_count(data.size(), chunk_bytes_);
    h.sha256 = sha256_hex(data);
    std::vector<std::string> out;
    for (std::uint32_t i = 0; i < h.count; ++i) {
        const ChunkSpan span = chunk_span(i, data.size(), chunk_bytes_);
        h.index = i;
        h.offset = span.offset;
        out.push_back(encode_chunk(h, std::string_view(data).substr(span.offset, span.size)));
    }
    return out;
}

std::string FakeTower::image_topic(const ImageId& id) const {
    return "GGS/FWT/" + tower_ + "/Image/" + id.camera;
}

std::string FakeTower::cam_event_topic() const {
    return "GGS/FWT/" + tower_ + "/CamEvent";
}

std::string FakeTower::cam_event(const ImageId& id) const {
    const nlohmann::ordered_json j = {
        {"tower", tower_},   {"camera", id.camera},       {"heading", 0},   {"timestamp", id.ms},
        {"file", id.file()}, {"bytes", bytes(id).size()}, {"id", id.text()}};
    return j.dump();
}

void FakeTower::publish(const std::string& topic, const std::string& payload) {
    if (!client_->publish(topic, payload.data(), payload.size(), 1, false)
             ->wait_for(std::chrono::seconds(10)))
        throw std::runtime_error("FakeTower: publish to " + topic + " not acknowledged");
}

void FakeTower::publish_all(const std::vector<std::pair<std::string, std::string>>& messages,
                            std::size_t window) {
    std::deque<mqtt::delivery_token_ptr> pending;
    for (const auto& [topic, payload] : messages) {
        pending.push_back(client_->publish(topic, payload.data(), payload.size(), 1, false));
        while (pending.size() > window) {
            pending.front()->wait_for(std::chrono::seconds(30));
            pending.pop_front();
        }
    }
    for (auto& t : pending)
        if (!t->wait_for(std::chrono::seconds(30)))
            throw std::runtime_error("FakeTower: a publish was not acknowledged");
}

std::vector<std::string> FakeTower::fetches() const {
    std::lock_guard lock(mutex_);
    return fetches_;
}

bool FakeTower::wait_fetches(std::size_t n, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return fetches_.size() >= n; });
}

void FakeTower::on_command(std::string payload) {
    // A worker's catch-up listing (`files`) is not what the fetch tests count; this tower
    // does not answer it, as an older tower would not.
    const auto j = nlohmann::json::parse(payload, nullptr, false);
    if (j.is_object() && j.value("cmd", "") == "files") return;
    {
        std::lock_guard lock(mutex_);
        fetches_.push_back(payload);
        if (answer_) todo_.push_back(std::move(payload));
    }
    changed_.notify_all();
}

void FakeTower::respond() {
    std::unique_lock lock(mutex_);
    while (true) {
        changed_.wait(lock, [this] { return stop_ || !todo_.empty(); });
        if (stop_) return;
        const std::string payload = std::move(todo_.front());
        todo_.pop_front();
        lock.unlock();
        try {
            answer(payload);
        } catch (const std::exception&) {
            // the test sees the file missing
        }
        lock.lock();
    }
}

// The tower's side of `fetch` (docs/delivery.md): the listed chunks, or all, then the ack.
void FakeTower::answer(const std::string& payload) {
    const auto j = nlohmann::json::parse(payload, nullptr, false);
    if (!j.is_object() || j.value("cmd", "") != "fetch") return;
    const auto parsed = parse_image_id(tower_ + "/" + j.value("file", ""));
    nlohmann::json ack = {{"id", j.value("id", "")}, {"ok", true}};
    bool known = false;
    if (parsed) {
        std::lock_guard lock(mutex_);
        known = files_.contains(parsed->text());
    }
    if (!known) {
        ack["ok"] = false;
        ack["error"] = "no such file";
    } else {
        const auto all = chunks(*parsed);
        std::vector<std::pair<std::string, std::string>> out;
        if (j.contains("chunks")) {
            for (const auto& i : j["chunks"])
                if (i.get<std::size_t>() < all.size())
                    out.emplace_back(image_topic(*parsed), all[i.get<std::size_t>()]);
        } else {
            for (const auto& c : all)
                out.emplace_back(image_topic(*parsed), c);
        }
        publish_all(out);
    }
    publish("GGS/FWT/" + tower_ + "/CommandAck", ack.dump());
}

IngestUnderTest::IngestUnderTest(std::vector<std::string> args, std::filesystem::path log)
    : args_(std::move(args)), log_(std::move(log)) {}

void IngestUnderTest::start(std::chrono::milliseconds timeout) {
    std::vector<std::string> argv{bin_path("firegimbal-ingest")};
    argv.insert(argv.end(), args_.begin(), args_.end());
    process_ = Process::spawn(argv, log_);
    const std::size_t before = subscribed_seen_;
    if (!wait_until([&] { return count_of(log(), "MQTT: subscribed") > before; }, timeout))
        throw std::runtime_error("firegimbal-ingest did not subscribe in time:\n" + log());
    subscribed_seen_ = count_of(log(), "MQTT: subscribed");
}

std::optional<int> IngestUnderTest::terminate(std::chrono::milliseconds timeout) {
    process_.signal(SIGTERM);
    return process_.wait_exit(timeout);
}

std::string IngestUnderTest::log() const {
    std::error_code ec;
    if (!std::filesystem::exists(log_, ec)) return {};
    return read_file(log_);
}

double metric_value(const std::string& text, const std::string& name) {
    for (auto at = text.find("\n" + name + "{"); at != std::string::npos;
         at = text.find("\n" + name + "{", at + 1)) {
        const auto close = text.find("} ", at);
        const auto end = text.find('\n', close);
        return std::stod(text.substr(close + 2, end - close - 2));
    }
    return -1;
}

}  // namespace fg::test
