#pragma once
// The `fetch` command's arguments (issue 14), checked the same way whichever way they
// come: the JSON Command {"cmd":"fetch","file":"RGB/1765572000123.jxl","chunks":[3,7]},
// the console's `fetch RGB/1765572000123.jxl 3 7`, firegimbalctl's `fetch FILE`.
//
// The file must be a saved image's name under the storage root, `<camera>/<ms>.jxl`
// (core/image_chunk.hpp parse_stored_file): so `..`, an absolute path or any other file
// is refused here, by its name. A symbolic link under the root is refused where the file
// is opened (io/stored_file.hpp), by the kernel. Pure: no I/O.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/operator_command.hpp"

namespace fg {

/// At most this many chunk indices in one fetch (a station asks again for more).
inline constexpr std::size_t kMaxFetchChunks = 1024;

/// The command, or why not: names the field and what is allowed.
std::variant<op::Fetch, std::string> make_fetch(std::string_view file,
                                                const std::vector<std::int64_t>& chunks);

/// "FILE [CHUNK...]" (indices separated by blanks or commas), as the console takes it.
std::variant<op::Fetch, std::string> parse_fetch_words(std::string_view words);

}  // namespace fg
