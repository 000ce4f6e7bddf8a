// core/sha256 against coreutils' sha256sum (a real, independent implementation) on a
// file of a few MB fed in uneven pieces, as image delivery hashes a saved image.
#include <gtest/gtest.h>

#include <random>

#include "core/sha256.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

TEST(Sha256Sum, AStreamedHashOfAFileEqualsSha256sumOfIt) {
    TempDir dir("fg-sha256");
    std::string bytes(3 * 1024 * 1024 + 17, '\0');
    std::mt19937_64 rng(42);
    for (auto& c : bytes)
        c = static_cast<char>(rng());
    write_file(dir.path() / "image.jxl", bytes);

    auto p = Process::spawn({"/usr/bin/sha256sum", (dir.path() / "image.jxl").string()},
                            dir.path() / "sum.txt");
    ASSERT_EQ(p.wait_exit(30s), 0) << read_file(dir.path() / "sum.txt");
    const std::string expected = read_file(dir.path() / "sum.txt").substr(0, 64);

    Sha256 h;
    for (std::size_t at = 0; at < bytes.size(); at += 65521)  // a prime: pieces never align
        h.update(std::string_view(bytes).substr(at, 65521));
    EXPECT_EQ(h.hex_digest(), expected);
    EXPECT_EQ(sha256_hex(bytes), expected);
}

}  // namespace
}  // namespace fg::test
