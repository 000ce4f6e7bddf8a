// Black-box: the `files` Command (docs/mqtt-api.md "Command") on the real `firegimbal
// --sim` against a real mosquitto. It lists every saved image, oldest first, exactly the
// files on the tower's disk; a small limit gives pages that chain through "next" without
// splitting one capture time; since/until bound the span; bad fields are refused with an
// error naming them; firegimbalctl files prints the same names.

#include <gtest/gtest.h>

#include <algorithm>

#include "core/image_index.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

/// The names ordered as the tower lists them: by capture time, then camera.
std::vector<std::string> by_time(const std::set<std::string>& files) {
    std::vector<ImageKey> keys;
    for (const std::string& f : files)
        keys.push_back(*image_key_of(f));
    std::sort(keys.begin(), keys.end());
    std::vector<std::string> out;
    for (const ImageKey& k : keys)
        out.push_back(k.relative_path());
    return out;
}

UnixMs time_of(const std::string& file) {
    return image_key_of(file)->timestamp;
}

class FilesListingE2E : public TowerTest {
  protected:
    FilesListingE2E() : TowerTest(Options{.dir_prefix = "fg-e2e-files"}) {}

    /// The ack's JSON for `command` (fields after "cmd":"files"), matched by its id:
    /// the pause's ack may still be on its way (it follows the pause's Status).
    Json ask(const std::string& fields) {
        const std::string id = "q" + std::to_string(++asked_);
        probe_.clear();
        probe_.publish(topic("Command"), R"({"cmd":"files","id":")" + id + "\"" + fields + "}");
        const auto ack = wait_json(
            probe_, "CommandAck", [&](const Json& j) { return j.value("id", "") == id; }, 10s);
        EXPECT_TRUE(ack) << fields << "\n" << tower_.log();
        return ack.value_or(Json::object());
    }
    int asked_ = 0;
    /// The Status messages received while `count` commands `cmd` ran one after the other.
    int statuses_during(int count, const std::string& cmd) {
        probe_.clear();
        for (int i = 0; i < count; ++i)
            probe_.publish(topic("Command"),
                           R"({"cmd":")" + cmd + R"(","id":"s)" + std::to_string(i) + "\"}");
        const std::string last = "s" + std::to_string(count - 1);
        EXPECT_TRUE(wait_json(
            probe_, "CommandAck", [&](const Json& j) { return j.value("id", "") == last; }, 10s));
        int statuses = 0;
        for (const Received& m : probe_.messages())
            statuses += m.topic == topic("Status");
        return statuses;
    }
    static std::vector<std::string> names(const Json& ack) {
        return ack.value("files", std::vector<std::string>{});
    }
};

TEST_F(FilesListingE2E, ListsEverySavedImageInPagesAndSpansAndRefusesBadFields) {
    tower_.config().cameras({"RGB", "NIR"}, 160, 120);
    tower_.config().set("capture", "interval_s", 0.3);
    // No periodic Status during the test: each one seen follows a command or a change.
    tower_.config().set("mqtt", "status_interval_s", 3600.0);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    ASSERT_TRUE(wait_until([&] { return saved_files(tower_.storage()).size() >= 10; }, 30s))
        << tower_.log();
    ASSERT_TRUE(pause_and_drain(probe_)) << tower_.log();
    const std::vector<std::string> saved = by_time(saved_files(tower_.storage()));

    const Json all = ask("");
    EXPECT_EQ(all.at("ok"), true) << all;
    EXPECT_EQ(names(all), saved);
    EXPECT_TRUE(all.at("next").is_null()) << all;

    // Pages of about 3: the two cameras of one cycle share a time and stay together.
    std::vector<std::string> paged;
    std::size_t pages = 0;
    for (UnixMs since = 0;;) {
        const Json page = ask(R"(,"limit":3,"since":)" + std::to_string(since));
        ASSERT_EQ(page.at("ok"), true) << page;
        const auto got = names(page);
        ASSERT_FALSE(got.empty()) << page;
        EXPECT_LE(got.size(), 4u) << page;
        paged.insert(paged.end(), got.begin(), got.end());
        ++pages;
        if (page.at("next").is_null()) break;
        since = page.at("next").get<UnixMs>();
        EXPECT_GT(since, time_of(got.back())) << "a capture time split between pages: " << page;
        ASSERT_LT(pages, saved.size()) << "the pages do not end";
    }
    EXPECT_EQ(paged, saved);
    EXPECT_GT(pages, 2u);

    const UnixMs from = time_of(saved[2]), to = time_of(saved[7]);
    std::vector<std::string> inside;
    for (const std::string& f : saved)
        if (time_of(f) >= from && time_of(f) < to) inside.push_back(f);
    EXPECT_EQ(names(ask(",\"since\":" + std::to_string(from) + ",\"until\":" + std::to_string(to))),
              inside);

    const std::map<std::string, std::string> refused = {
        {R"(,"since":-1)", R"("since" must be)"},
        {R"(,"until":"soon")", R"("until" must be an integer of Unix milliseconds)"},
        {R"(,"limit":0)", R"("limit" holds 0; allowed: 1 to 1000)"},
        {R"(,"since":5,"until":4)", R"("until" (4) is before "since" (5))"},
        {R"(,"file":"RGB/1.jxl")", R"(unknown field "file" for cmd "files")"},
    };
    for (const auto& [fields, why] : refused) {
        const Json ack = ask(fields);
        EXPECT_EQ(ack.value("ok", true), false) << fields;
        EXPECT_NE(ack.value("error", "").find(why), std::string::npos) << fields << ": " << ack;
        EXPECT_FALSE(ack.contains("files")) << ack;
    }

    // A listing changes nothing, so it publishes no Status, as each pause does. The
    // gimbal has long stopped: a Status seen now is one the commands caused.
    EXPECT_LT(statuses_during(20, "files"), 5) << "a Status was published for a listing";
    EXPECT_GE(statuses_during(20, "pause"), 20) << "the count above would miss a Status";

    const auto out = dir_.path() / "ctl.out";
    auto ctl = Process::spawn({bin_path("firegimbalctl"), "-b", broker_.uri(), "files"}, out);
    ASSERT_EQ(ctl.wait_exit(30s), 0) << read_file(out);
    std::string expected;
    for (const std::string& f : saved)
        expected += f + "\n";
    expected += std::to_string(saved.size()) + " files\n";
    EXPECT_EQ(read_file(out), expected);
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
