// tools/ingest/ingest_config: firegimbal-ingest's flags and ingest.ini.
#include "ingest_config.hpp"

#include <gtest/gtest.h>
#include <sysexits.h>

namespace fg::ingest {
namespace {

using namespace std::chrono_literals;

int error_code(std::string_view text, std::string* what = nullptr) {
    Settings s;
    try {
        apply_ini(text, "ingest.ini", s);
    } catch (const IngestError& e) {
        if (what) *what = e.what();
        return e.code();
    }
    return 0;
}

TEST(IngestConfig, KeysSetTheirSettings) {
    Settings s;
    apply_ini(
        "[ingest]\nfetch = off\nfetch_after_s = 0.5\nfetch_attempts = 2\n"
        "claim_timeout_s = 5\n[metrics]\ntextfile = /m.prom\ninterval_s = 1\n"
        "[mqtt]\nsession_expiry_s = 0\nusername = u\n",
        "ingest.ini", s);
    EXPECT_FALSE(s.fetch.enabled);
    EXPECT_EQ(s.fetch.after, 500ms);
    EXPECT_EQ(s.fetch.attempts, 2u);
    EXPECT_EQ(s.claim_timeout, 5000ms);
    EXPECT_EQ(s.metrics_textfile, "/m.prom");
    EXPECT_EQ(s.metrics_interval, 1000ms);
    EXPECT_EQ(s.session_expiry_s, 0u);
    EXPECT_EQ(s.username, "u");
}

TEST(IngestConfig, DefaultsAreTheDocumentedOnes) {
    const Settings s;
    EXPECT_TRUE(s.fetch.enabled);
    EXPECT_EQ(s.fetch.after, 30s);
    EXPECT_EQ(s.fetch.attempts, 5u);
    EXPECT_EQ(s.session_expiry_s, 86'400u);
    EXPECT_EQ(s.scan_interval, 1s);
}

TEST(IngestConfig, ABadValueNamesTheKeyAndWhatIsAllowedExit78) {
    std::string what;
    EXPECT_EQ(error_code("[ingest]\nfetch_after_s = 0\n", &what), EX_CONFIG);
    EXPECT_NE(what.find("[ingest] fetch_after_s = '0': must be a number of seconds in (0, 86400]"),
              std::string::npos)
        << what;
    EXPECT_EQ(error_code("[ingest]\nfetch = maybe\n", &what), EX_CONFIG);
    EXPECT_NE(what.find("must be on or off"), std::string::npos);
    EXPECT_EQ(error_code("[ingest]\nfetch_attempts = 0\n", &what), EX_CONFIG);
    EXPECT_NE(what.find("[1, 1000]"), std::string::npos);
}

TEST(IngestConfig, UnknownKeysSectionsAndRepeatsAreErrors) {
    std::string what;
    EXPECT_EQ(error_code("[ingest]\nfetch_after = 3\n", &what), EX_CONFIG);
    EXPECT_NE(what.find("allowed: fetch, fetch_after_s"), std::string::npos) << what;
    EXPECT_EQ(error_code("[storage]\nroot = /x\n", &what), EX_CONFIG);
    EXPECT_NE(what.find("no section [storage]"), std::string::npos) << what;
    EXPECT_EQ(error_code("[ingest]\nfetch = on\nfetch = off\n", &what), EX_CONFIG);
    EXPECT_NE(what.find("given twice"), std::string::npos);
    EXPECT_EQ(error_code("just words\n", &what), EX_CONFIG);
}

Cli parse(std::vector<std::string> args) {
    args.insert(args.begin(), "firegimbal-ingest");
    std::vector<const char*> argv;
    for (const auto& a : args)
        argv.push_back(a.c_str());
    return parse_cli(static_cast<int>(argv.size()), argv.data());
}

int usage_code(std::vector<std::string> args) {
    try {
        parse(std::move(args));
    } catch (const IngestError& e) {
        return e.code();
    }
    return 0;
}

TEST(IngestConfig, FlagsAndTheirErrorsExit64) {
    const Cli cli = parse(
        {"-b", "tcp://127.0.0.1:1883", "--archive", "/a", "--group", "g1", "--client-id", "w-1.a"});
    EXPECT_EQ(cli.settings.uris, (std::vector<std::string>{"tcp://127.0.0.1:1883"}));
    EXPECT_EQ(cli.settings.group, "g1");
    EXPECT_EQ(cli.settings.client_id, "w-1.a");
    EXPECT_EQ(usage_code({"--archive", "/a"}), EX_USAGE);
    EXPECT_EQ(usage_code({"-b", "http://x:1", "--archive", "/a"}), EX_USAGE);
    EXPECT_EQ(usage_code({"-b", "tcp://h:1"}), EX_USAGE);
    EXPECT_EQ(usage_code({"-b", "tcp://h:1", "--archive", "/a", "--group", "a/b"}), EX_USAGE);
    EXPECT_EQ(usage_code({"-b", "tcp://h:1", "--archive", "/a", "--client-id", "../x"}), EX_USAGE);
    EXPECT_EQ(usage_code({"--bogus"}), EX_USAGE);
}

TEST(IngestConfig, TheDefaultClientIdIsStableAndNamesHostAndGroup) {
    EXPECT_EQ(default_client_id("station.example.org", "g1"),
              "firegimbal-ingest-station-example-org-g1");
    EXPECT_EQ(default_client_id("st", ""), "firegimbal-ingest-st");
    EXPECT_TRUE(is_client_id(default_client_id("a.b", "")));
}

}  // namespace
}  // namespace fg::ingest
