#include "io/metrics_textfile.hpp"

#include <cstdint>
#include <span>

#include "io/posix_file.hpp"

namespace fg {

std::string write_metrics_textfile(const std::filesystem::path& path, const std::string& text) {
    const auto bytes = std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    const WriteOutcome out =
        write_file_durably(DurableTarget{path, true, true, 0644}, bytes, FileOps::system());
    return out.ok() ? std::string() : "metrics textfile: " + out.error;
}

}  // namespace fg
