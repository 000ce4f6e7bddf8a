#include "app/sim_tower.hpp"

#include <spdlog/spdlog.h>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>
#include <sstream>

#include "app/component_settings.hpp"
#include "io/thread_name.hpp"
#include "sim/control_fifo.hpp"
#include "sim/sim_controller.hpp"

namespace fg {

SimTower::SimTower(const Config& config)
    : cameras_([&] {
          std::vector<std::string> names;
          for (const auto& c : cameras_to_run(config, true))
              names.push_back(c.name);
          return names;
      }()),
      controller_(std::make_unique<SimController>(io_, config.sim,
                                                  config.motion.stationary_is_moving,
                                                  config.sim.link, config.sim.start_heading_deg)) {
    if (!config.sim.control_fifo.empty()) {
        control_ = std::make_unique<ControlFifo>(io_, config.sim.control_fifo,
                                                 [this](const std::string& line) {
                                                     // The simulator's io_context thread.
                                                     control(line);
                                                 });
        control_->start();
    }
    controller_->start();
    thread_ = std::jthread([this] {
        name_this_thread("fg-sim-gimbal");
        auto guard = boost::asio::make_work_guard(io_);
        io_.run();
    });
}

SimTower::~SimTower() {
    boost::asio::post(io_, [this] {
        controller_->stop();
        if (control_) control_->stop();
        io_.stop();
    });
    if (thread_.joinable()) thread_.join();
}

void SimTower::control(const std::string& line) {
    const auto camera = parse_camera_power_line(line, cameras_);
    if (!camera) {
        std::istringstream words(line);
        std::string word, extra;
        if (words >> word && word == "clear" && !(words >> extra))
            power_->all_on();  // `clear`: every fault off, the cameras' too
        controller_->control_logged(line);
        return;
    }
    if (const auto* error = std::get_if<std::string>(&*camera)) {
        spdlog::warn("{}", *error);
        return;
    }
    const auto& c = std::get<CameraPowerLine>(*camera);
    spdlog::info("sim control '{}'", line);
    power_->set(c.camera, c.on);
}

std::string SimTower::device_path() const {
    return controller_->device_path();
}

double SimTower::heading() const {
    return controller_->heading();
}

}  // namespace fg
