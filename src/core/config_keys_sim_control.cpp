#include "core/config_keys_sim_control.hpp"

#include "core/config_key_kinds.hpp"

namespace fg::config {

// The [sim] keys of the in-process simulator's plumbing: fault injection, the start
// heading, view cache.
std::vector<GlobalKey> sim_control_keys() {
    return {
        text_key<Config>(
            {"sim", "control_fifo", "path",
             "with --sim: a FIFO made at this path whose lines inject the simulated "
             "controller's faults (stall on, garble on, ...); empty = none"},
            false, [](Config & c) -> auto& { return c.sim.control_fifo; }),
        text_key<Config>(
            {"sim", "link", "path",
             "with --sim: the pty is opened through a symlink kept at this path, so "
             "`unplug on|off` can re-create it at the same path; empty = /dev/pts/N"},
            false, [](Config & c) -> auto& { return c.sim.link; }),
        num_key<Config>(
            {"sim", "start_heading_deg", "deg",
             "with --sim: where the simulated gimbal stands at start-up"},
            {0, 360, false, true}, [](Config & c) -> auto& { return c.sim.start_heading_deg; }),
        int_key<Config>(
            {"sim", "frame_cache_mb", "MB", "views kept once drawn; 0 = draw each"}, 0, 65536,
            [](Config & c) -> auto& { return c.sim.frame_cache_mb; }),
    };
}

}  // namespace fg::config
