#include "core/config_keys_motion.hpp"

#include "core/config_key_kinds.hpp"

namespace fg::config {

std::vector<GlobalKey> motion_arrival_keys() {
    return {
        num_key<Config>({"motion", "arrival_tolerance_deg", "deg",
                         "a kd move counts as arrived only within this of its heading"},
                        {0.01, 180},
                        [](Config& c) -> double& { return c.motion.arrival_tolerance_deg; }),
    };
}

}  // namespace fg::config
