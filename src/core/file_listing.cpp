#include "core/file_listing.hpp"

#include <charconv>

#include "core/text.hpp"

namespace fg {

namespace {

constexpr const char* kTimeRule = "Unix milliseconds >= 0, e.g. 1765572000000";

std::optional<std::int64_t> number_of(std::string_view word) {
    std::int64_t n = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
    if (ec != std::errc{} || end != word.data() + word.size()) return std::nullopt;
    return n;
}

}  // namespace

std::variant<op::Files, std::string> make_files(std::int64_t since,
                                                std::optional<std::int64_t> until,
                                                std::int64_t limit) {
    if (since < 0) return "\"since\" must be " + std::string(kTimeRule);
    if (until && *until < since) {
        return "\"until\" (" + std::to_string(*until) + ") is before \"since\" (" +
               std::to_string(since) + "); allowed: " + kTimeRule + ", not before since";
    }
    if (limit < 1 || limit > kMaxListedFiles) {
        return "\"limit\" holds " + std::to_string(limit) + "; allowed: 1 to " +
               std::to_string(kMaxListedFiles) + " names (ask again from \"next\" for more)";
    }
    return op::Files{since, until, static_cast<std::uint32_t>(limit)};
}

std::variant<op::Files, std::string> parse_files_words(std::string_view words) {
    return parse_files_words(split_words(words, " \t"));
}

std::variant<op::Files, std::string> parse_files_words(const std::vector<std::string_view>& parts) {
    if (parts.size() > 2)
        return std::string("files takes at most SINCE and UNTIL (") + kTimeRule + ")";
    std::int64_t since = 0;
    std::optional<std::int64_t> until;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const auto n = number_of(parts[i]);
        const char* name = i == 0 ? "SINCE" : "UNTIL";
        if (!n) {
            return std::string(name) + " '" + std::string(parts[i].substr(0, 40)) +
                   "' is not a number; allowed: " + kTimeRule;
        }
        (i == 0 ? since : until.emplace()) = *n;
    }
    return make_files(since, until);
}

std::string listing_text(const FileListing& page) {
    std::string text;
    for (const std::string& f : page.files)
        text += f + "\n";
    text += std::to_string(page.files.size()) + (page.files.size() == 1 ? " file" : " files");
    if (page.next)
        text +=
            "; more from " + std::to_string(*page.next) + ": files " + std::to_string(*page.next);
    return text + "\n";
}

FileListing list_files(const ImageIndex::Entries& entries, const op::Files& request) {
    FileListing page;
    std::optional<UnixMs> last;  // the capture time of the last name listed
    for (auto it = entries.lower_bound(ImageKey{request.since, {}}); it != entries.end(); ++it) {
        const UnixMs t = it->first.timestamp;
        if (request.until && t >= *request.until) break;
        // Full, and this is a new capture time: the next page starts here.
        if (page.files.size() >= request.limit && t != last) {
            page.next = t;
            break;
        }
        page.files.push_back(it->first.relative_path());
        last = t;
    }
    return page;
}

}  // namespace fg
