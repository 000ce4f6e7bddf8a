// The image lane behind BrokerSession ([delivery] mode = full and fetch, issue 14) on a
// fake MqttLink and a manually run io_context: chunks after the CamEvents, one in flight,
// durable records that resume after a restart at the first unacknowledged chunk, files
// that vanished dropped and counted, and fetch confined to the storage root.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "app/broker_session.hpp"
#include "core/chunk_assembly.hpp"
#include "core/image_chunk.hpp"
#include "core/sha256.hpp"
#include "tests/support/fake_mqtt_link.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

const std::string kImageRgb = "GGS/FWT/T01/Image/RGB";
const std::string kEvents = "GGS/FWT/T01/CamEvent";

std::string random_bytes(std::size_t n, unsigned seed) {
    std::mt19937 gen(seed);
    std::string s(n, '\0');
    for (char& c : s)
        c = static_cast<char>(gen() & 0xff);
    return s;
}

class BrokerSessionImages : public ::testing::Test {
  protected:
    BrokerSessionImages() {
        config_.tower.name = "T01";
        config_.mqtt.uris = {"tcp://fake:1883"};
        config_.storage.root = (dir_.path() / "images").string();
        config_.mqtt.outbox_dir = (dir_.path() / "outbox").string();
        config_.delivery.mode = DeliveryMode::Full;
        config_.delivery.chunk_kb = 1;  // 1024-byte chunks
        std::filesystem::create_directories(dir_.path() / "images" / "RGB");
        open_session();
    }
    void open_session() {
        session_.reset();
        BrokerSession::Hooks hooks;
        hooks.on_control = [](const std::string&, const std::string&, bool) {};
        hooks.on_connection = [](bool, const std::string&) {};
        hooks.on_error = [this](const std::string& e) { errors_.push_back(e); };
        hooks.on_image_file = [this](const std::string& f, bool pending) { pending_[f] = pending; };
        session_ = std::make_unique<BrokerSession>(io_, config_, hooks, links_.factory(io_));
        session_->start();
    }
    void poll() {
        io_.restart();
        io_.poll();
    }
    FakeMqttLink& link() { return links_.last(); }
    std::string save(const std::string& file, std::size_t bytes, unsigned seed = 1) {
        const std::string data = random_bytes(bytes, seed);
        std::ofstream(dir_.path() / "images" / file, std::ios::binary) << data;
        return data;
    }
    void queue(const std::string& file, const std::string& data) {
        session_->publish_image(file, data.size(), sha256_hex(data));
    }
    /// Acknowledges every chunk the lane publishes until it has nothing in flight.
    /// `from`: how many publishes on the topic came before (not returned, not acked).
    std::vector<FakeMqttLink::Published> ack_all_chunks(std::size_t from = 0) {
        std::vector<FakeMqttLink::Published> sent;
        for (std::size_t acked = from;;) {
            const auto on_topic = link().published_on(kImageRgb);
            if (on_topic.size() == acked) return sent;
            for (; acked < on_topic.size(); ++acked) {
                sent.push_back(on_topic[acked]);
                link().ack(on_topic[acked].id);
            }
            poll();
        }
    }

    TempDir dir_{"fg-broker-images"};
    Config config_;
    boost::asio::io_context io_;
    FakeMqttLinks links_;
    std::unique_ptr<BrokerSession> session_;
    std::vector<std::string> errors_;
    std::map<std::string, bool> pending_;
};

ImageChunk parsed(const FakeMqttLink::Published& p) {
    auto c = parse_chunk(p.payload);
    if (auto* e = std::get_if<std::string>(&c)) ADD_FAILURE() << *e;
    return std::get<ImageChunk>(c);
}

TEST_F(BrokerSessionImages, AQueuedFileGoesOutChunkByChunkOneInFlightAndReassemblesExactly) {
    link().connect();
    poll();
    const std::string data = save("RGB/1000.jxl", 3 * 1024 + 100);
    queue("RGB/1000.jxl", data);
    ASSERT_EQ(link().published_on(kImageRgb).size(), 1u) << "more than one chunk in flight";
    EXPECT_EQ(link().published_on(kImageRgb)[0].qos, 1);
    const auto sent = ack_all_chunks();
    ASSERT_EQ(sent.size(), 4u);
    ChunkAssembly assembly(parsed(sent[0]).header);
    for (std::size_t i = 0; i < sent.size(); ++i) {
        const ImageChunk c = parsed(sent[i]);
        EXPECT_EQ(c.header.index, i) << "chunks out of order";
        EXPECT_EQ(c.header.id, "T01/RGB/1000.jxl");
        assembly.take(c);
    }
    ASSERT_TRUE(assembly.complete());
    const auto file = assembly.assemble();
    EXPECT_EQ(file.error, "");
    EXPECT_EQ(file.bytes, data);
    EXPECT_EQ(session_->images().counters().chunks_sent, 4u);
    EXPECT_EQ(session_->images().counters().images_sent, 1u);
    EXPECT_EQ(session_->images().counters().chunk_bytes_sent, data.size());
    EXPECT_EQ(session_->images().backlog(), 0u);
}

TEST_F(BrokerSessionImages, ACamEventPublishedWhileAChunkIsInFlightGoesOutAtOnce) {
    link().connect();
    poll();
    const std::string data = save("RGB/1000.jxl", 5000);
    queue("RGB/1000.jxl", data);
    ASSERT_EQ(link().published_on(kImageRgb).size(), 1u);
    CamEvent e;
    e.tower = "T01";
    e.camera = "RGB";
    e.timestamp = 2000;
    e.file = "RGB/2000.jxl";
    session_->publish_event(e);
    EXPECT_EQ(link().published_on(kEvents).size(), 1u) << "the CamEvent waited behind chunks";
    EXPECT_EQ(link().published().back().topic, kEvents);
    EXPECT_EQ(link().published_on(kImageRgb).size(), 1u) << "only one chunk may be in flight";
}

TEST_F(BrokerSessionImages, WhileCamEventsWaitNoChunkIsPublished) {
    const std::string data = save("RGB/1000.jxl", 2000);
    queue("RGB/1000.jxl", data);  // disconnected: queued
    CamEvent e;
    e.tower = "T01";
    e.camera = "RGB";
    e.timestamp = 1000;
    e.file = "RGB/1000.jxl";
    session_->publish_event(e);
    link().connect();
    poll();
    const auto all = link().published();
    ASSERT_FALSE(all.empty());
    EXPECT_EQ(all.front().topic, kEvents) << "a chunk went before a waiting CamEvent";
}

TEST_F(BrokerSessionImages, ARestartResumesAtTheFirstUnacknowledgedChunk) {
    link().connect();
    poll();
    const std::string data = save("RGB/1000.jxl", 6 * 1024);
    queue("RGB/1000.jxl", data);
    for (int i = 0; i < 3; ++i) {  // chunks 0, 1, 2 acknowledged
        link().ack(link().published_on(kImageRgb).back().id);
        poll();
    }
    ASSERT_EQ(link().published_on(kImageRgb).size(), 4u);  // chunk 3 in flight, never acked
    open_session();                                        // as after a SIGKILL
    EXPECT_EQ(session_->images().backlog(), 3u) << "chunks 3, 4, 5 should be left";
    link().connect();
    poll();
    const auto resent = ack_all_chunks();
    ASSERT_EQ(resent.size(), 3u);
    EXPECT_EQ(parsed(resent[0]).header.index, 3u) << "did not resume at the first unacked chunk";
    EXPECT_EQ(parsed(resent[2]).header.index, 5u);
}

TEST_F(BrokerSessionImages, ALostConnectionResendsOnlyTheChunkInFlight) {
    link().connect();
    poll();
    const std::string data = save("RGB/1000.jxl", 3 * 1024);
    queue("RGB/1000.jxl", data);
    link().ack(link().published_on(kImageRgb).back().id);
    poll();  // chunk 0 acked, chunk 1 in flight
    link().drop("gone");
    poll();
    const std::size_t before = link().published_on(kImageRgb).size();
    ASSERT_EQ(before, 2u);
    link().connect();
    poll();
    const auto after = ack_all_chunks(before);
    std::vector<std::uint32_t> indices;
    for (const auto& p : after)
        indices.push_back(parsed(p).header.index);
    EXPECT_EQ(indices, (std::vector<std::uint32_t>{1, 2}))
        << "chunk 1 was in flight when the link dropped: it alone is sent again";
}

TEST_F(BrokerSessionImages, AFileDeletedBeforeItsChunksWentIsDroppedCountedAndReleased) {
    const std::string data = save("RGB/1000.jxl", 2 * 1024);
    queue("RGB/1000.jxl", data);
    EXPECT_TRUE(pending_["RGB/1000.jxl"]) << "retention was not told the file is pending";
    std::filesystem::remove(dir_.path() / "images" / "RGB" / "1000.jxl");
    link().connect();
    poll();
    EXPECT_TRUE(link().published_on(kImageRgb).empty());
    EXPECT_EQ(session_->images().counters().chunks_failed, 2u);
    EXPECT_FALSE(pending_["RGB/1000.jxl"]);
    ASSERT_FALSE(errors_.empty());
    EXPECT_NE(errors_.back().find("RGB/1000.jxl"), std::string::npos) << errors_.back();
    EXPECT_NE(errors_.back().find("no such file"), std::string::npos) << errors_.back();
}

TEST_F(BrokerSessionImages, RetentionIsReleasedWhenTheLastChunkIsAcknowledged) {
    link().connect();
    poll();
    const std::string data = save("RGB/1000.jxl", 2 * 1024);
    queue("RGB/1000.jxl", data);
    link().ack(link().published_on(kImageRgb).back().id);
    poll();
    EXPECT_TRUE(pending_["RGB/1000.jxl"]);
    ack_all_chunks();
    EXPECT_FALSE(pending_["RGB/1000.jxl"]);
}

TEST_F(BrokerSessionImages, AFetchOfSomeChunksSendsOnlyThoseWithTheWholeFilesHash) {
    link().connect();
    poll();
    const std::string data = save("RGB/1000.jxl", 8 * 1024 + 1);
    const CommandResult r = session_->fetch(op::Fetch{"RGB/1000.jxl", {3, 7, 9, 40}});
    EXPECT_TRUE(r.ok) << r.error;
    const auto sent = ack_all_chunks();
    std::vector<std::uint32_t> indices;
    for (const auto& p : sent) {
        const ImageChunk c = parsed(p);
        indices.push_back(c.header.index);
        EXPECT_EQ(c.header.sha256, sha256_hex(data));
        EXPECT_EQ(c.header.count, 9u);
        const ChunkSpan span = chunk_span(c.header.index, data.size(), 1024);
        EXPECT_EQ(c.data, std::string_view(data).substr(span.offset, span.size));
    }
    EXPECT_EQ(indices, (std::vector<std::uint32_t>{3, 7})) << "9 and 40 do not exist";
}

TEST_F(BrokerSessionImages, AFetchOfAMissingFileIsRefusedNamingIt) {
    const CommandResult r = session_->fetch(op::Fetch{"RGB/5.jxl", {}});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, "fetch: \"RGB/5.jxl\": no such file under the storage root");
}

TEST_F(BrokerSessionImages, AFetchThroughASymbolicLinkIsRefusedByTheKernel) {
    const auto outside = dir_.path() / "secret.jxl";
    std::ofstream(outside) << "not an image of the tower";
    std::filesystem::create_symlink(outside, dir_.path() / "images" / "RGB" / "7.jxl");
    std::filesystem::create_directories(dir_.path() / "elsewhere");
    std::ofstream(dir_.path() / "elsewhere" / "8.jxl") << "outside";
    std::filesystem::create_directory_symlink(dir_.path() / "elsewhere",
                                              dir_.path() / "images" / "NIR");
    link().connect();
    poll();
    const CommandResult file_link = session_->fetch(op::Fetch{"RGB/7.jxl", {}});
    EXPECT_FALSE(file_link.ok);
    EXPECT_NE(file_link.error.find("symbolic link: refused"), std::string::npos) << file_link.error;
    const CommandResult folder_link = session_->fetch(op::Fetch{"NIR/8.jxl", {}});
    EXPECT_FALSE(folder_link.ok);
    EXPECT_NE(folder_link.error.find("symbolic link: refused"), std::string::npos)
        << folder_link.error;
    EXPECT_TRUE(link().published_on(kImageRgb).empty());
    EXPECT_TRUE(link().published_on("GGS/FWT/T01/Image/NIR").empty());
}

TEST_F(BrokerSessionImages, ARateCapHoldsTheNextChunkUntilTheFirstHasPaidForItself) {
    config_.delivery.max_kbps = 8;  // 1000 bytes/s: a 1 KiB chunk pays for about a second
    open_session();
    link().connect();
    poll();
    const std::string data = save("RGB/1000.jxl", 3 * 1024);
    queue("RGB/1000.jxl", data);
    link().ack(link().published_on(kImageRgb).back().id);
    poll();
    EXPECT_EQ(link().published_on(kImageRgb).size(), 1u) << "the cap let a second chunk go at once";
    EXPECT_EQ(session_->images().backlog(), 2u);
}

}  // namespace
}  // namespace fg::test
