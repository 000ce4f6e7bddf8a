#include "io/camera/sim_camera_power.hpp"

#include <algorithm>
#include <sstream>

namespace fg {

void SimCameraPower::set(const std::string& camera, bool on) {
    std::lock_guard lock(mutex_);
    if (on) {
        off_.erase(camera);
    } else {
        off_.insert(camera);
    }
}

void SimCameraPower::all_on() {
    std::lock_guard lock(mutex_);
    off_.clear();
}

bool SimCameraPower::on(const std::string& camera) const {
    std::lock_guard lock(mutex_);
    return !off_.contains(camera);
}

std::optional<CameraPowerParse> parse_camera_power_line(std::string_view line,
                                                        const std::vector<std::string>& cameras) {
    std::istringstream words{std::string(line)};
    std::string verb, camera, state, extra;
    words >> verb;
    if (verb != "camera") return std::nullopt;
    words >> camera >> state;
    std::string names;
    for (const auto& c : cameras)
        names += (names.empty() ? "" : ", ") + c;
    if (camera.empty() || (state != "on" && state != "off") || (words >> extra))
        return CameraPowerParse("sim control '" + std::string(line) +
                                "' not understood; allowed: camera NAME off|on (NAME one of " +
                                names + ")");
    if (std::find(cameras.begin(), cameras.end(), camera) == cameras.end())
        return CameraPowerParse("sim control '" + std::string(line) + "': no camera '" + camera +
                                "'; allowed: " + names);
    return CameraPowerParse(CameraPowerLine{camera, state == "on"});
}

}  // namespace fg
