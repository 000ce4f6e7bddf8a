// core/text.hpp: the byte-wise helpers every parser uses.
#include "core/text.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

using Words = std::vector<std::string_view>;

TEST(Text, TrimDropsAsciiBlanksOnly) {
    EXPECT_EQ(trim(" \t a b \r\n"), "a b");
    EXPECT_EQ(trim("\xc2\xa0x"), "\xc2\xa0x");  // a no-break space is data
    EXPECT_EQ(trim("   "), "");
}

TEST(Text, SplitWordsDropsEmptyRunsBetweenAnySeparator) {
    EXPECT_EQ(split_words("RGB/1.jxl 3,7", " \t,"), (Words{"RGB/1.jxl", "3", "7"}));
    EXPECT_EQ(split_words(" ,, a\t\tb ,", " \t,"), (Words{"a", "b"}));
    EXPECT_EQ(split_words("", " "), Words{});
    EXPECT_EQ(split_words("   ", " "), Words{});
    EXPECT_EQ(split_words("one", " "), Words{"one"});
}

}  // namespace
}  // namespace fg
