// docs/configuration.md and the comments of core/config.hpp against the key
// table (core/config_keys.cpp, the source of describe_keys() and --help): every
// key documented once, with the unit, allowed values and default the parser
// really uses, and no range in a comment that the parser does not enforce.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/config_keys.hpp"
#include "core/config_parser.hpp"

namespace fg {
namespace {

std::string read_source(const std::string& rel) {
    std::ifstream in(std::string(FG_SOURCE_DIR) + "/" + rel, std::ios::binary);
    EXPECT_TRUE(in) << "cannot open " << rel;
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string strip(std::string s) {
    std::erase(s, '`');
    const auto b = s.find_first_not_of(' ');
    const auto e = s.find_last_not_of(' ');
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

struct Row {
    std::string unit, allowed, default_text;
};

// "| `section.key` | meaning | unit | allowed | default |": the meaning may hold
// '|' (|Xerr|), so the last three cells are counted from the right.
std::map<std::string, std::vector<Row>> doc_rows(const std::string& doc) {
    std::map<std::string, std::vector<Row>> rows;
    std::istringstream in(doc.substr(doc.find("## Keys")));
    std::string line;
    while (std::getline(in, line)) {
        if (!line.starts_with("| `")) continue;
        std::vector<std::string> cells;
        std::size_t start = 1;
        for (auto bar = line.find('|', start); bar != std::string::npos;
             bar = line.find('|', start)) {
            cells.push_back(line.substr(start, bar - start));
            start = bar + 1;
        }
        if (cells.size() < 5) continue;
        const auto n = cells.size();
        rows[strip(cells[0])].push_back(
            Row{strip(cells[n - 3]), strip(cells[n - 2]), strip(cells[n - 1])});
    }
    return rows;
}

template <class Spec>
void expect_documented(const std::map<std::string, std::vector<Row>>& rows, const std::string& id,
                       const Spec& k) {
    auto it = rows.find(id);
    ASSERT_NE(it, rows.end()) << id << " has no row in docs/configuration.md";
    ASSERT_EQ(it->second.size(), 1u) << id << " is documented more than once";
    const Row& r = it->second.front();
    const std::string row =
        "| `" + id + "` | ... | " + k.unit + " | " + k.allowed + " | `" + k.default_text + "` |";
    EXPECT_EQ(r.unit, k.unit) << id << ": unit; the row should read\n" << row;
    EXPECT_EQ(r.allowed, k.allowed) << id << ": allowed; the row should read\n" << row;
    EXPECT_EQ(r.default_text, k.default_text) << id << ": default; the row should read\n" << row;
}

TEST(ConfigDocs, EveryKeyHasOneRowWithTheParsersUnitAllowedValuesAndDefault) {
    const auto rows = doc_rows(read_source("docs/configuration.md"));
    std::size_t keys = 0;
    for (const auto& k : config::global_keys()) {
        expect_documented(rows, k.section + "." + k.key, k);
        ++keys;
    }
    for (const auto& k : config::camera_keys()) {
        expect_documented(rows, "camera.NAME." + k.key, k);
        ++keys;
    }
    EXPECT_EQ(rows.size(), keys) << "docs/configuration.md documents a key the parser lacks";
}

TEST(ConfigDocs, HelpTextShowsEveryKeysAllowedValuesAndDefault) {
    const std::string help = describe_keys();
    for (const auto& k : config::global_keys()) {
        EXPECT_NE(help.find("  " + k.key + " = " + k.default_text + "\n"), std::string::npos)
            << k.key;
        EXPECT_NE(help.find(k.allowed), std::string::npos) << k.key;
    }
    for (const auto& k : config::camera_keys()) {
        EXPECT_NE(help.find("  " + k.key + " = " + k.default_text + "\n"), std::string::npos)
            << "camera.NAME." << k.key;
        EXPECT_NE(help.find(k.allowed), std::string::npos) << "camera.NAME." << k.key;
    }
}

// The allowed text of the key a config.hpp comment names: "[section] key" in
// struct Config, "key, unit [a, b]" or "key = a|b" in CameraConfig; or nullptr.
const std::string* allowed_for_comment(const std::string& line, bool in_camera) {
    static const std::regex global(R"(\[([a-z]+)\] ([a-z_]+)\b)");
    static const std::regex camera(R"(///<\s*([a-z_]+)\s*[,=])");
    std::smatch m;
    if (!in_camera && std::regex_search(line, m, global)) {
        const auto* k = config::find_global_key(m[1].str(), m[2].str());
        return k ? &k->allowed : nullptr;
    }
    if (in_camera && std::regex_search(line, m, camera)) {
        const auto* k = config::find_camera_key(m[1].str());
        return k ? &k->allowed : nullptr;
    }
    return nullptr;
}

TEST(ConfigDocs, EveryRangeInConfigHppCommentsIsTheOneTheParserEnforces) {
    std::istringstream in(read_source("src/core/config.hpp"));
    static const std::regex range(R"([\[(]-?[0-9.e]+, -?[0-9.e]+[\])])");
    static const std::regex dotted(R"([0-9]\.\.[0-9])");
    std::string line;
    bool in_camera = false;
    std::size_t checked = 0;
    while (std::getline(in, line)) {
        if (line.find("struct CameraConfig {") != std::string::npos) in_camera = true;
        if (line.find("struct Config {") != std::string::npos) in_camera = false;
        const std::string* allowed = allowed_for_comment(line, in_camera);
        if (!allowed) continue;
        EXPECT_FALSE(std::regex_search(line, dotted)) << "write ranges as [a, b]: " << line;
        for (std::sregex_iterator it(line.begin(), line.end(), range), end; it != end; ++it) {
            EXPECT_NE(allowed->find(it->str()), std::string::npos)
                << line << "\n  the parser allows: " << *allowed;
            ++checked;
        }
    }
    EXPECT_GT(checked, 40u) << "the comment format changed: this test reads too little";
}

}  // namespace
}  // namespace fg
