#include "app/sim_tower.hpp"

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/post.hpp>

#include "sim/sim_controller.hpp"

namespace fg {

SimTower::SimTower(const Config& config)
    : controller_(
          std::make_unique<SimController>(io_, config.sim, config.motion.stationary_is_moving)) {
    controller_->start();
    thread_ = std::jthread([this] {
        auto guard = boost::asio::make_work_guard(io_);
        io_.run();
    });
}

SimTower::~SimTower() {
    boost::asio::post(io_, [this] {
        controller_->stop();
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
