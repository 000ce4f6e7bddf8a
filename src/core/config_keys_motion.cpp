#include "core/config_keys_motion.hpp"

#include "core/config_key_kinds.hpp"

namespace fg::config {

std::vector<GlobalKey> motion_arrival_keys() {
    return {
        num_key<Config>({"motion", "arrival_tolerance_deg", "deg",
                         "a kd move counts as arrived only within this of its heading"},
                        {0.01, 180},
                        [](Config& c) -> double& { return c.motion.arrival_tolerance_deg; }),
        enum_key<Config>(
            {"motion", "reuse_rest", "",
             "a cycle at the previous cycle's kd heading, the gimbal provably at "
             "rest since (no command, every line still), sends no new stop and "
             "triggers on the next still line (docs/capture-cycle.md)"},
            std::vector<std::pair<std::string, bool>>{{"true", true}, {"false", false}},
            [](Config& c) -> bool& { return c.motion.reuse_rest; }, "true"),
        int_key<Config>({"motion", "rest_line_max_age_ms", "ms",
                         "a reused rest triggers at once while its newest still line is at "
                         "most this old; 0 = wait for a line after the previous kept trigger"},
                        0, 1000, [](Config& c) -> int& { return c.motion.rest_line_max_age_ms; }),
    };
}

}  // namespace fg::config
