#include "core/motor_command.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace fg {
namespace {

// Heading in [0, 360), at most 2 decimals, no trailing zeros: "123.4", "0", "359.99".
std::string format_heading(double heading_deg) {
    if (!std::isfinite(heading_deg)) {
        throw std::invalid_argument("kd heading is not finite, allowed a finite number of degrees");
    }
    double h = std::fmod(heading_deg, 360.0);
    if (h < 0.0) h += 360.0;
    h = std::round(h * 100.0) / 100.0;
    if (h >= 360.0) h -= 360.0;  // 359.999 rounds up to 360.00, which is north again
    std::array<char, 32> buf{};
    const auto [end, ec] =
        std::to_chars(buf.data(), buf.data() + buf.size(), h + 0.0, std::chars_format::fixed, 2);
    std::string text(buf.data(), ec == std::errc{} ? end : buf.data());
    while (text.back() == '0')
        text.pop_back();
    if (text.back() == '.') text.pop_back();
    return text;
}

// The controller reads ASCII lines: a newline inside would split one command into two.
void check_raw(const std::string& line) {
    if (line.empty()) throw std::invalid_argument("raw command is empty, allowed printable ASCII");
    for (std::size_t i = 0; i < line.size(); ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        if (c < 0x20 || c >= 0x7f) {
            throw std::invalid_argument("raw command has byte " + std::to_string(c) +
                                        " at offset " + std::to_string(i) +
                                        ", allowed printable ASCII (32..126) without CR/LF");
        }
    }
}

}  // namespace

std::string encode_command(const MotorCommand& c) {
    return std::visit(
        [](const auto& v) -> std::string {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, cmd::Stop>) {
                return "p";
            } else if constexpr (std::is_same_v<T, cmd::DriveTo>) {
                return "kd" + format_heading(v.heading_deg);
            } else {
                check_raw(v.line);
                return v.line;
            }
        },
        c);
}

std::vector<HomingStep> homing_sequence() {
    return {{"r", false}, {"e", false}, {"q", true}, {"y", false}, {"ud56", false}};
}

}  // namespace fg
