#include "core/fetch_request.hpp"

#include <algorithm>
#include <charconv>

#include "core/image_chunk.hpp"
#include "core/text.hpp"

namespace fg {

namespace {

constexpr const char* kFileRule =
    "a saved image \"<CAMERA>/<ms>.jxl\" relative to the storage root, e.g. "
    "RGB/1765572000123.jxl (no \"..\", no leading \"/\", nothing else)";

std::string shown(std::string_view text) {
    std::string s(text.substr(0, 80));
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return "\"" + s + (text.size() > 80 ? "...\"" : "\"");
}

}  // namespace

std::variant<op::Fetch, std::string> make_fetch(std::string_view file,
                                                const std::vector<std::int64_t>& chunks) {
    if (!parse_stored_file(file))
        return "\"file\" must be " + std::string(kFileRule) + " (got " + shown(file) + ")";
    if (chunks.size() > kMaxFetchChunks) {
        return "\"chunks\" lists " + std::to_string(chunks.size()) + " indices; allowed: at most " +
               std::to_string(kMaxFetchChunks) + " (ask again for the rest)";
    }
    op::Fetch f{std::string(file), {}};
    for (const std::int64_t i : chunks) {
        if (i < 0 || i >= static_cast<std::int64_t>(kMaxChunkCount)) {
            return "\"chunks\" holds " + std::to_string(i) + "; allowed: chunk indices in [0, " +
                   std::to_string(kMaxChunkCount - 1) + "]";
        }
        f.chunks.push_back(static_cast<std::uint32_t>(i));
    }
    std::sort(f.chunks.begin(), f.chunks.end());
    f.chunks.erase(std::unique(f.chunks.begin(), f.chunks.end()), f.chunks.end());
    return f;
}

std::variant<op::Fetch, std::string> parse_fetch_words(std::string_view words) {
    const auto parts = split_words(words, " \t,");
    if (parts.empty()) return "fetch needs FILE: " + std::string(kFileRule);
    std::vector<std::int64_t> chunks;
    for (std::size_t i = 1; i < parts.size(); ++i) {
        std::int64_t n = -1;
        const auto [end, ec] =
            std::from_chars(parts[i].data(), parts[i].data() + parts[i].size(), n);
        if (ec != std::errc{} || end != parts[i].data() + parts[i].size()) {
            return "chunk " + shown(parts[i]) + " is not a number; allowed: chunk indices in [0, " +
                   std::to_string(kMaxChunkCount - 1) + "] after FILE";
        }
        chunks.push_back(n);
    }
    return make_fetch(parts[0], chunks);
}

}  // namespace fg
