#pragma once
// --sim: the simulated motor controller in this process, on its own thread
// and io_context (it is a separate device), behind a real pty so the daemon's
// serial code is the one exercised. With [sim] control_fifo its faults are injected
// through a FIFO, as with firegimbal-sim --control (docs/simulator.md), and the sim
// cameras can be switched off and on there (`camera NAME off|on`).

#include <boost/asio/io_context.hpp>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/config.hpp"
#include "io/camera/sim_camera_power.hpp"

namespace fg {

class ControlFifo;
class SimController;

class SimTower {
  public:
    /// Throws std::system_error when the pty or [sim] control_fifo cannot be made.
    explicit SimTower(const Config& config);
    ~SimTower();  ///< stops the simulator thread
    SimTower(const SimTower&) = delete;
    SimTower& operator=(const SimTower&) = delete;

    /// The pty the daemon opens as its serial device.
    std::string device_path() const;
    /// The gimbal's true heading (thread-safe): what simulated cameras see.
    double heading() const;
    /// The sim cameras' power switches, set by `camera NAME off|on` on the control FIFO.
    std::shared_ptr<const SimCameraPower> camera_power() const { return power_; }

  private:
    /// A control FIFO line: a camera switch here, anything else to the motor simulator.
    void control(const std::string& line);  // the simulator's thread

    std::vector<std::string> cameras_;  ///< names `camera NAME` may use
    std::shared_ptr<SimCameraPower> power_ = std::make_shared<SimCameraPower>();
    boost::asio::io_context io_;
    std::unique_ptr<SimController> controller_;
    std::unique_ptr<ControlFifo> control_;  ///< null without [sim] control_fifo
    std::jthread thread_;
};

}  // namespace fg
