// libFuzzer target: any bytes as a config file either parse to a Config that
// passes validation, or are rejected with a ConfigError that names a place.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/config_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        fg::Config c = fg::parse_config(text, "fuzz.ini", {});
        if (c.cameras.size() > 4) std::abort();  // validation must have refused it
    } catch (const fg::ConfigError& e) {
        if (std::string_view(e.what()).empty()) std::abort();  // every error says something
    }
    return 0;
}
