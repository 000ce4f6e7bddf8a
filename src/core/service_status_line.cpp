#include "core/service_status_line.hpp"

#include <cstdio>

namespace fg {

namespace {

std::string one_decimal(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

// Mode and where the gimbal points: the mode says "point" and the target, the
// heading is the last telemetry's (unknown before the first valid line).
std::string motion_part(const StatusReport& s) {
    std::string out = s.mode;
    if (s.mode == "point" && s.target_heading) out += " " + one_decimal(*s.target_heading);
    out += s.telemetry ? ", heading " + one_decimal(s.telemetry->hdg) : ", heading unknown";
    if (!s.motion.capture_held.empty()) out += ", capture held (" + s.motion.capture_held + ")";
    return out;
}

std::string links_part(const StatusReport& s) {
    std::size_t online = 0;
    for (const auto& [name, up] : s.cameras_online)
        online += up ? 1 : 0;
    const Counters& c = s.counters;
    return std::to_string(c.frames_saved) + " saved, " + std::to_string(c.frames_failed) +
           " failed, " + std::to_string(c.frames_dropped) + " dropped, serial " +
           (s.serial_open ? "open" : "closed") + ", cameras " + std::to_string(online) + "/" +
           std::to_string(s.cameras_online.size()) + ", broker " +
           (s.broker.connected ? "connected" : "disconnected");
}

void make_one_line(std::string& text) {
    for (char& ch : text) {
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = ' ';
    }
}

// Cut at a UTF-8 character boundary so journald and systemctl never see half a character.
void cut_to_fit(std::string& text) {
    if (text.size() <= kServiceStatusMaxBytes) return;
    std::size_t end = kServiceStatusMaxBytes - 3;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80)
        --end;
    text.resize(end);
    text += "...";
}

}  // namespace

std::string service_status_line(const StatusReport& s, std::string_view note) {
    std::string line;
    if (!note.empty()) line = std::string(note) + "; ";
    line += motion_part(s) + ", " + links_part(s);
    if (!s.last_error.empty()) line += "; last error: " + s.last_error;
    make_one_line(line);
    cut_to_fit(line);
    return line;
}

}  // namespace fg
