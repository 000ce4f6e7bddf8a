#pragma once
// [sim] control_fifo: the in-process simulator's fault-injection FIFO (docs/simulator.md).
// Kept out of config_keys.cpp so that table stays under its size limit.

#include <vector>

#include "core/config_keys.hpp"

namespace fg::config {

std::vector<GlobalKey> sim_control_keys();

}  // namespace fg::config
