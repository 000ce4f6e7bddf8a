#include "core/messages.hpp"

#include <nlohmann/json.hpp>

#include "core/live_status_json.hpp"

namespace fg {

namespace {

using OrderedJson = nlohmann::ordered_json;

// Strings come from config and error text; replace invalid UTF-8 instead of
// throwing, so building a message can never fail at run time.
std::string dump(const OrderedJson& j) {
    return j.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
}

OrderedJson telemetry_json(const MotorTelemetry& t) {
    OrderedJson j;
    j["Xenc"] = t.Xenc;
    j["Xerr"] = t.Xerr;
    j["sgt_val"] = t.sgt_val;
    j["sgt_stat"] = t.sgt_stat;
    j["is_moving"] = t.is_moving;
    j["control_status"] = t.control_status;
    j["hdg"] = t.hdg;
    j["deviation_warn"] = t.deviation_warn;
    j["humid"] = t.humid;
    j["temp"] = t.temp;
    j["fan_pwm"] = t.fan_pwm;
    return j;
}

OrderedJson counters_json(const Counters& c) {
    OrderedJson j;
    j["telemetry_lines"] = c.telemetry_lines;
    j["telemetry_rejected"] = c.telemetry_rejected;
    j["frames_saved"] = c.frames_saved;
    j["frames_dropped"] = c.frames_dropped;
    j["frames_failed"] = c.frames_failed;
    j["events_published"] = c.events_published;
    j["events_dropped"] = c.events_dropped;
    j["cycles_completed"] = c.cycles_completed;
    j["cycles_aborted"] = c.cycles_aborted;
    j["serial_reopens"] = c.serial_reopens;
    j["commands_refused"] = c.commands_refused;
    j["journal_records_skipped"] = c.journal_records_skipped;
    j["serial_commands_dropped"] = c.serial_commands_dropped;
    j["backlog_waits"] = c.backlog_waits;
    j["backlog_waits_expired"] = c.backlog_waits_expired;
    j["backlog_wait_ms"] = c.backlog_wait_ms;
    j["images_deleted"] = c.images_deleted;
    j["bytes_deleted"] = c.bytes_deleted;
    j["undelivered_deleted"] = c.undelivered_deleted;
    j["previews_sent"] = c.previews_sent;
    j["previews_failed"] = c.previews_failed;
    j["chunks_sent"] = c.chunks_sent;
    j["chunk_bytes_sent"] = c.chunk_bytes_sent;
    j["images_sent"] = c.images_sent;
    j["chunks_failed"] = c.chunks_failed;
    j["panoramas_saved"] = c.panoramas_saved;
    j["panoramas_failed"] = c.panoramas_failed;
    return j;
}

template <typename T>
OrderedJson or_null(const std::optional<T>& v) {
    return v ? OrderedJson(*v) : OrderedJson(nullptr);
}

OrderedJson broker_json(const BrokerState& b) {
    OrderedJson j;
    j["connected"] = b.connected;
    j["uri"] = b.uri;
    j["disconnected_since"] = or_null(b.disconnected_since);
    j["last_error"] = b.last_error.empty() ? OrderedJson(nullptr) : OrderedJson(b.last_error);
    j["last_error_at"] = or_null(b.last_error_at);
    j["failed_connects"] = b.failed_connects;
    j["reconnects"] = b.reconnects;
    return j;
}

OrderedJson camera_counters_json(const std::map<std::string, CameraCounters>& m) {
    OrderedJson all = OrderedJson::object();
    for (const auto& [name, c] : m) {
        OrderedJson j;
        j["frames_delivered"] = c.frames_delivered;
        j["settle_frames"] = c.settle_frames;
        j["triggers_dropped"] = c.triggers_dropped;
        j["frame_timeouts"] = c.frame_timeouts;
        j["frames_incomplete"] = c.frames_incomplete;
        j["frame_retries"] = c.frame_retries;
        j["frames_failed"] = c.frames_failed;
        j["reopens"] = c.reopens;
        j["open_failures"] = c.open_failures;
        j["state_reason"] =
            c.state_reason.empty() ? OrderedJson(nullptr) : OrderedJson(c.state_reason);
        all[name] = std::move(j);
    }
    return all;
}

// Issue 5: sweep plan, homing and motor health.
void add_motion(const MotionStatus& m, OrderedJson& j) {
    auto text = [](const std::string& s) {
        return s.empty() ? OrderedJson(nullptr) : OrderedJson(s);
    };
    j["sweep"] = {{"plan", m.plan},
                  {"stop_index", m.stop_index},
                  {"stops", m.stops},
                  {"capture", m.capture},
                  {"captures", m.captures},
                  {"heading", or_null(m.heading)},
                  {"resume_at", or_null(m.resume_at)}};
    j["homing"] = {{"active", m.homing},
                   {"step", text(m.homing_step)},
                   {"step_index", m.homing_step_index},
                   {"steps", m.homing_steps},
                   {"wait_until", or_null(m.homing_wait_until)},
                   {"result", m.homing_result}};
    j["health"] = {{"position_trusted", m.position_trusted},
                   {"faults", m.faults},
                   {"warnings", m.warnings},
                   {"last_fault", text(m.last_fault)}};
    j["capture_held"] = text(m.capture_held);
}

// An empty std::map must still serialise as {} (nlohmann's default null would not).
template <typename Map>
OrderedJson map_json(const Map& m) {
    OrderedJson j = OrderedJson::object();
    for (const auto& [name, value] : m)
        j[name] = value;
    return j;
}

}  // namespace

std::string to_json(const CamEvent& e) {
    OrderedJson j;
    j["tower"] = e.tower;
    j["camera"] = e.camera;
    j["heading"] = e.heading;
    j["timestamp"] = e.timestamp;
    j["file"] = e.file;
    j["bytes"] = e.bytes;
    j["width"] = e.width;
    j["height"] = e.height;
    j["cycle"] = e.cycle;
    j["id"] = e.id;
    j["seq"] = e.seq;
    if (e.recovered) j["recovered"] = true;
    if (!e.clock_trusted) j["clock_trusted"] = false;
    if (e.preview) j["preview"] = true;
    return dump(j);
}

std::string to_json(const StatusReport& s) {
    OrderedJson j;
    j["tower"] = s.tower;
    j["version"] = s.version;
    j["mode"] = s.mode;
    j["target_heading"] = s.target_heading ? OrderedJson(*s.target_heading) : OrderedJson(nullptr);
    j["telemetry"] = s.telemetry ? telemetry_json(*s.telemetry) : OrderedJson(nullptr);
    j["serial_open"] = s.serial_open;
    j["cameras_online"] = map_json(s.cameras_online);
    j["queue_depths"] = map_json(s.queue_depths);
    j["encoder_backlog"] = s.encoder_backlog;
    j["outbox_depth"] = s.outbox_depth;
    j["counters"] = counters_json(s.counters);
    j["last_error"] = s.last_error.empty() ? OrderedJson(nullptr) : OrderedJson(s.last_error);
    j["uptime_s"] = s.uptime_s;
    j["broker"] = broker_json(s.broker);
    j["outbox_bytes"] = s.outbox_bytes;
    j["camera_counters"] = camera_counters_json(s.camera_counters);
    add_motion(s.motion, j);
    j["storage"] = {{"used_mb", s.storage.used_mb},
                    {"free_mb", or_null(s.storage.free_mb)},
                    {"files", s.storage.files}};
    add_live_status(s.live, j);
    j["loop"] = {{"lag_ms", s.loop.last_ms}, {"lag_max_ms", s.loop.max_ms}};
    j["image_backlog"] = s.image_backlog;  // issue 14; appended: the order is a contract
    return dump(j);
}

std::string event_id(const std::string& tower, const std::string& file) {
    return tower + "/" + file;
}

std::string topic_for(const std::string& tower, const std::string& leaf) {
    return "GGS/FWT/" + tower + "/" + leaf;
}

}  // namespace fg
