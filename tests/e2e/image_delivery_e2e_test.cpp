// Black-box: [delivery] mode = full and the fetch command (issue 14) on the real
// `firegimbal --sim` against a real mosquitto. Every saved file arrives in chunks on
// Image/<camera> and reassembles byte-identical to the file on the tower's disk; a daemon
// SIGKILLed in the middle of a file resumes it at its first unacknowledged chunk after the
// restart (at most the one chunk in flight is sent twice); fetch sends one file or some of
// its chunks in mode none, and refuses names outside the storage root; firegimbalctl fetch
// writes the file and checks its hash.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <set>

#include "core/chunk_assembly.hpp"
#include "core/image_chunk.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

bool is_chunk(const Received& r) {
    return r.topic.starts_with(topic("Image/"));
}

/// The chunks the probe received, by image id: what a station reassembles.
struct Chunks {
    std::map<std::string, std::optional<ChunkAssembly>> files;
    std::map<std::pair<std::string, std::uint32_t>, int> copies;  ///< (id, index) -> received
    std::vector<std::pair<std::string, std::uint32_t>> order;

    void add_all(const std::vector<Received>& msgs) {
        for (const Received& r : msgs)
            if (is_chunk(r)) add(r);
    }
    void add(const Received& r) {
        auto parsed = parse_chunk(r.payload);
        const auto* c = std::get_if<ImageChunk>(&parsed);
        ASSERT_TRUE(c) << std::get<std::string>(parsed);
        EXPECT_EQ(r.topic, topic("Image/" + parse_image_id(c->header.id)->camera));
        auto& a = files[c->header.id];
        if (!a) a.emplace(c->header);
        a->take(*c);
        ++copies[{c->header.id, c->header.index}];
        order.emplace_back(c->header.id, c->header.index);
    }
    bool complete(const std::string& id) const {
        const auto it = files.find(id);
        return it != files.end() && it->second->complete();
    }
};

class ImageDeliveryE2E : public TowerTest {
  protected:
    ImageDeliveryE2E() : TowerTest(Options{.dir_prefix = "fg-e2e-images"}) {}

    void full_mode(int chunk_kb) {
        tower_.config().cameras({"RGB", "NIR"}, 320, 240);
        tower_.config().set("capture", "interval_s", 0.5);
        tower_.config()
            .set("delivery", "mode", "full")
            .set("delivery", "chunk_kb", static_cast<long long>(chunk_kb));
    }
    /// Waits until every chunk of `id` arrived (re-reading the probe's messages).
    bool wait_complete(Chunks& chunks, const std::string& id, std::chrono::milliseconds timeout) {
        return wait_until(
            [&] {
                chunks = Chunks{};
                chunks.add_all(probe_.messages());
                return chunks.complete(id);
            },
            timeout);
    }
    std::string saved(const std::string& file) const { return read_file(tower_.storage() / file); }
};

TEST_F(ImageDeliveryE2E, EverySavedFileArrivesInChunksByteIdenticalToTheTowersFile) {
    full_mode(4);  // a 320x240 frame is several 4 KiB chunks
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    int n = 0;
    ASSERT_TRUE(wait_event(probe_, [&](const Json&) { return ++n >= 6; })) << tower_.log();
    const std::vector<Json> evs = events(probe_);
    Chunks chunks;
    for (const Json& e : evs) {
        const std::string id = e.at("id");
        ASSERT_TRUE(wait_complete(chunks, id, 20s)) << "the chunks of " << id << " never all came\n"
                                                    << tower_.log();
        const auto file = chunks.files.at(id)->assemble();
        EXPECT_EQ(file.error, "");
        EXPECT_EQ(file.bytes, saved(e.at("file"))) << id << " differs from the tower's file";
        EXPECT_EQ(file.bytes.size(), e.at("bytes").get<std::size_t>());
        EXPECT_GT(chunks.files.at(id)->layout().count, 1u) << "the test should split files";
    }
    const auto s = wait_status(probe_, [&](const Json& j) {
        return j.at("counters").at("images_sent").get<std::size_t>() >= evs.size();
    });
    ASSERT_TRUE(s) << "Status never counted the images sent";
    EXPECT_EQ(s->at("counters").at("chunks_failed"), 0);
    tower_.stop();
}

TEST_F(ImageDeliveryE2E, ADaemonKilledMidFileResumesItAtTheFirstUnacknowledgedChunk) {
    full_mode(1);                                          // many small chunks per file
    tower_.config().set("delivery", "max_kbps", 160LL);    // 20 kB/s: a file takes seconds
    tower_.config().set("capture", "interval_s", 3600LL);  // one cycle, at start
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const auto first = wait_event(probe_, [](const Json&) { return true; });
    ASSERT_TRUE(first) << tower_.log();
    // Kill once a few chunks of some file are through, long before its last.
    std::string id;
    std::uint32_t count = 0;
    ASSERT_TRUE(probe_.wait_for(
        [&](const Received& r) {
            if (!is_chunk(r)) return false;
            auto p = parse_chunk(r.payload);
            const auto* c = std::get_if<ImageChunk>(&p);
            if (!c || c->header.index < 3) return false;
            id = c->header.id;
            count = c->header.count;
            return true;
        },
        20s))
        << tower_.log();
    ASSERT_GT(count, 8u) << "the file is too short to be killed in the middle";
    tower_.process().signal(SIGKILL);
    ASSERT_TRUE(tower_.process().wait_exit(10s));
    Chunks before;
    before.add_all(probe_.messages());
    ASSERT_FALSE(before.complete(id)) << "the file was complete before the kill";
    std::uint32_t received = 0;
    for (std::uint32_t i = 0; i < count; ++i)
        received += static_cast<std::uint32_t>(before.copies.count({id, i}));
    tower_.start();
    Chunks after;
    ASSERT_TRUE(wait_complete(after, id, 60s)) << "the file never completed after the restart\n"
                                               << tower_.log();
    int twice = 0;
    for (std::uint32_t i = 0; i < count; ++i)
        twice += std::max(0, after.copies.at({id, i}) - 1);
    EXPECT_LE(twice, 1) << "more chunks sent twice than the one in flight";
    // The first chunk of the file after the restart is the first one not yet received
    // (or the one in flight, received but unacknowledged).
    std::size_t k = 0;
    std::uint32_t seen = 0;
    for (; k < after.order.size(); ++k) {
        if (after.order[k].first != id) continue;
        if (++seen > received) break;
    }
    ASSERT_LT(k, after.order.size());
    EXPECT_GE(after.order[k].second + 1, received) << "the restart began before the resume point";
    EXPECT_LE(after.order[k].second, received) << "the restart skipped chunks";
    const auto file = after.files.at(id)->assemble();
    EXPECT_EQ(file.error, "");
    EXPECT_EQ(file.bytes, saved(parse_image_id(id)->file()));
    tower_.stop();
}

TEST_F(ImageDeliveryE2E, FetchSendsOneFileOrSomeOfItsChunksInModeNone) {
    tower_.config().cameras({"RGB"}, 320, 240);
    tower_.config().set("capture", "interval_s", 3600LL).set("delivery", "chunk_kb", 2LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const auto e = wait_event(probe_, [](const Json&) { return true; });
    ASSERT_TRUE(e) << tower_.log();
    const std::string file = e->at("file"), id = e->at("id");
    EXPECT_FALSE(probe_.wait_for(is_chunk, 1s)) << "mode none sent a chunk by itself";

    auto ack = send_command(probe_, R"({"cmd":"fetch","id":"f1","file":")" + file + "\"}");
    ASSERT_TRUE(ack) << tower_.log();
    EXPECT_EQ(json_of(*ack)->at("ok"), true) << ack->payload;
    Chunks whole;
    ASSERT_TRUE(wait_complete(whole, id, 20s)) << tower_.log();
    EXPECT_EQ(whole.files.at(id)->assemble().bytes, saved(file));

    ack = send_command(probe_,
                       R"({"cmd":"fetch","id":"f2","file":")" + file + R"(","chunks":[1,2]})");
    ASSERT_TRUE(ack);
    EXPECT_EQ(json_of(*ack)->at("ok"), true) << ack->payload;
    std::set<std::uint32_t> indices;
    ASSERT_TRUE(wait_until(
        [&] {
            Chunks some;
            some.add_all(probe_.messages());
            indices.clear();
            for (const auto& [key, n] : some.copies)
                if (key.first == id) indices.insert(key.second);
            return indices.size() >= 2;
        },
        10s));
    EXPECT_EQ(indices, (std::set<std::uint32_t>{1, 2}));
    tower_.stop();
}

TEST_F(ImageDeliveryE2E, AFetchOutsideTheStorageRootIsRefusedAndSendsNothing) {
    tower_.config().cameras({"RGB"}, 160, 120);
    tower_.config().set("capture", "interval_s", 3600LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    ASSERT_TRUE(wait_event(probe_, [](const Json&) { return true; })) << tower_.log();
    write_file(dir_.path() / "secret.jxl", "outside the root");
    std::filesystem::create_symlink(dir_.path() / "secret.jxl", tower_.storage() / "RGB" / "9.jxl");
    const std::map<std::string, std::string> refused = {
        {"../secret.jxl", "\"file\" must be a saved image"},
        {"/etc/passwd", "\"file\" must be a saved image"},
        {"RGB/9.jxl", "symbolic link: refused"},
        {"RGB/8.jxl", "no such file"},
    };
    int n = 0;
    for (const auto& [file, why] : refused) {
        const std::string id = "x" + std::to_string(++n);
        probe_.clear();
        probe_.publish(topic("Command"),
                       R"({"cmd":"fetch","id":")" + id + R"(","file":")" + file + "\"}");
        const auto ack = wait_json(
            probe_, "CommandAck", [&](const Json& j) { return j.value("id", "") == id; }, 10s);
        ASSERT_TRUE(ack) << file;
        EXPECT_EQ(ack->at("ok"), false) << file;
        EXPECT_NE(ack->value("error", "").find(why), std::string::npos) << file << ": " << *ack;
    }
    EXPECT_FALSE(probe_.wait_for(is_chunk, 1s)) << "a refused fetch sent a chunk";
    tower_.stop();
}

TEST_F(ImageDeliveryE2E, FiregimbalctlFetchWritesTheFileAndChecksItsHash) {
    tower_.config().cameras({"NIR"}, 320, 240);
    tower_.config().set("capture", "interval_s", 3600LL).set("delivery", "chunk_kb", 3LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const auto e = wait_event(probe_, [](const Json&) { return true; });
    ASSERT_TRUE(e) << tower_.log();
    const std::string file = e->at("file");
    const auto out = dir_.path() / "fetched.jxl";
    const auto log = dir_.path() / "ctl.out";
    auto ctl = Process::spawn(
        {bin_path("firegimbalctl"), "-b", broker_.uri(), "fetch", file, "-o", out.string()}, log);
    const auto rc = ctl.wait_exit(30s);
    ASSERT_TRUE(rc) << read_file(log);
    EXPECT_EQ(*rc, 0) << read_file(log);
    EXPECT_EQ(read_file(out), saved(file));
    EXPECT_NE(read_file(log).find("ok, written to " + out.string()), std::string::npos)
        << read_file(log);

    auto missing = Process::spawn(
        {bin_path("firegimbalctl"), "-b", broker_.uri(), "fetch", "NIR/1.jxl", "-o", out.string()},
        log);
    EXPECT_EQ(missing.wait_exit(30s), 1) << read_file(log);
    EXPECT_NE(read_file(log).find("no such file"), std::string::npos) << read_file(log);
    EXPECT_EQ(read_file(out), saved(file)) << "a refused fetch touched the output";
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
