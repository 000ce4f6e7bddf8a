#include "core/journal_stream_id.hpp"

#include <charconv>

namespace fg {

namespace {

std::optional<std::uint64_t> whole_number(std::string_view text) {
    std::uint64_t v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
    return v;
}

}  // namespace

std::optional<JournalStreamId> parse_journal_stream(std::string_view value) {
    const auto colon = value.find(':');
    if (colon == std::string_view::npos) return std::nullopt;
    const auto device = whole_number(value.substr(0, colon));
    const auto inode = whole_number(value.substr(colon + 1));
    if (!device || !inode) return std::nullopt;
    return JournalStreamId{*device, *inode};
}

}  // namespace fg
