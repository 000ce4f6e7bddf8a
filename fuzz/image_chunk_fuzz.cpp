// libFuzzer target for image delivery's chunk payload (core/image_chunk.hpp), what a
// station's ingest reads from the broker: raw bytes -> parse_chunk.
//
// Invariants (any violation aborts, which libFuzzer reports as a crash):
// - an accepted chunk has a CamEvent id that splits into valid names (no path in it can
//   leave the archive), index < count <= kMaxChunkCount, and its bytes fit in the file
//   at its offset;
// - an accepted chunk encodes back to a payload that parses to the same header and bytes;
// - a refusal is printable ASCII (it reaches logs: no payload byte passes through).
#include <cstdint>
#include <string_view>
#include <variant>

#include "core/image_chunk.hpp"
#include "fuzz_check.hpp"

namespace {

using fg::fuzz::check;

bool printable(std::string_view s) {
    for (const unsigned char c : s)
        if (c < 0x20 || c > 0x7e) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view payload(reinterpret_cast<const char*>(data), size);
    const auto parsed = fg::parse_chunk(payload);
    if (const auto* why = std::get_if<std::string>(&parsed)) {
        check(printable(*why), "refusal is not printable ASCII", payload);
        return 0;
    }
    const auto& chunk = std::get<fg::ImageChunk>(parsed);
    const auto& h = chunk.header;
    check(fg::parse_image_id(h.id).has_value(), "accepted an id that is not one", payload);
    check(h.index < h.count && h.count <= fg::kMaxChunkCount, "index or count out of range",
          payload);
    check(h.offset <= h.bytes && chunk.data.size() <= h.bytes - h.offset,
          "accepted bytes that do not fit the file", payload);
    const std::string again = fg::encode_chunk(h, chunk.data);
    const auto back = fg::parse_chunk(again);
    check(std::holds_alternative<fg::ImageChunk>(back), "a re-encoded chunk is refused", payload);
    const auto& b = std::get<fg::ImageChunk>(back);
    check(b.header == h && b.data == chunk.data, "a re-encoded chunk parses differently", payload);
    return 0;
}
