#include "core/config_keys_sim_control.hpp"

#include "core/config_key_kinds.hpp"

namespace fg::config {

std::vector<GlobalKey> sim_control_keys() {
    return {
        text_key<Config>(
            {"sim", "control_fifo", "path",
             "with --sim: a FIFO made at this path whose lines inject the simulated "
             "controller's faults (stall on, garble on, ...); empty = none"},
            false, [](Config & c) -> auto& { return c.sim.control_fifo; }),
    };
}

}  // namespace fg::config
