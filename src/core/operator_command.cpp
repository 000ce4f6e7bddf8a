#include "core/operator_command.hpp"

#include <type_traits>

namespace fg {

const char* command_name(const OperatorCommand& c) {
    return std::visit(
        [](const auto& cmd) -> const char* {
            using T = std::decay_t<decltype(cmd)>;
            if constexpr (std::is_same_v<T, op::Point>) return "point";
            if constexpr (std::is_same_v<T, op::Sweep>) return "sweep";
            if constexpr (std::is_same_v<T, op::Pause>) return "pause";
            if constexpr (std::is_same_v<T, op::Capture>) return "capture";
            if constexpr (std::is_same_v<T, op::Init>) return "init";
            return "raw";
        },
        c);
}

}  // namespace fg
