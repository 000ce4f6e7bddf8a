#pragma once
// The `files` command (docs/mqtt-api.md "Command"): which saved images the tower holds
// in a span of capture times, so a station can find what it never received (a broker
// that acknowledged a CamEvent and its chunks, then lost them) and fetch it.
//
//   {"cmd":"files","since":1765572000000,"until":1765575600000,"limit":500}
//   -> {"id":...,"ok":true,"files":["NIR/1765572000123.jxl","RGB/1765572000123.jxl"],
//       "next":null}
//
// `since` (inclusive) and `until` (exclusive) are Unix ms of the file names; a page
// holds at most `limit` names, oldest first, and never splits one capture time between
// pages (the cameras of one cycle share it); `next` is the `since` of the next page (the
// first capture time left out; null: nothing more). The names come from the
// retention index (core/image_index.hpp): no folder is read. Pure: no I/O.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/image_index.hpp"
#include "core/operator_command.hpp"

namespace fg {

/// The command from its fields, or why not (names the field and what is allowed).
std::variant<op::Files, std::string> make_files(std::int64_t since,
                                                std::optional<std::int64_t> until,
                                                std::int64_t limit = kDefaultListedFiles);

/// "[SINCE [UNTIL]]" (Unix ms, separated by blanks), as the console takes it.
std::variant<op::Files, std::string> parse_files_words(std::string_view words);
/// The same, already split into words (firegimbalctl's arguments).
std::variant<op::Files, std::string> parse_files_words(const std::vector<std::string_view>& parts);

/// The page as the console and firegimbalctl print it: one name a line, then what is
/// left ("more: files NEXT" or "N file(s)").
std::string listing_text(const FileListing& page);

/// The page of `entries` (the index, oldest first) that `request` asks for.
FileListing list_files(const ImageIndex::Entries& entries, const op::Files& request);

}  // namespace fg
