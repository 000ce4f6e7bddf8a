#include "app/sim_tower.hpp"

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>

#include "sim/control_fifo.hpp"
#include "sim/sim_controller.hpp"

namespace fg {

SimTower::SimTower(const Config& config)
    : controller_(
          std::make_unique<SimController>(io_, config.sim, config.motion.stationary_is_moving)) {
    if (!config.sim.control_fifo.empty()) {
        control_ = std::make_unique<ControlFifo>(io_, config.sim.control_fifo,
                                                 [this](const std::string& line) {
                                                     // The simulator's io_context thread.
                                                     controller_->control_logged(line);
                                                 });
        control_->start();
    }
    controller_->start();
    thread_ = std::jthread([this] {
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

std::string SimTower::device_path() const {
    return controller_->device_path();
}

double SimTower::heading() const {
    return controller_->heading();
}

}  // namespace fg
