#include "ctl_fetch.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/chunk_assembly.hpp"
#include "core/command_message.hpp"
#include "core/fetch_request.hpp"
#include "core/image_chunk.hpp"
#include "core/messages.hpp"
#include "ctl_commands.hpp"
#include "io/wall_clock.hpp"

namespace fg::ctl {
namespace {

op::Fetch checked_request(const Options& o) {
    auto f = make_fetch(o.args.at(0), {});
    if (auto* bad = std::get_if<std::string>(&f)) throw CtlError(kExUsage, "fetch: " + *bad);
    return std::get<op::Fetch>(std::move(f));
}

void write_atomically(const std::filesystem::path& to, const std::string& bytes) {
    const std::filesystem::path tmp = to.string() + ".part";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) throw CtlError(kExUnavailable, "cannot write " + tmp.string());
    }
    std::error_code ec;
    std::filesystem::rename(tmp, to, ec);
    if (ec) throw CtlError(kExUnavailable, "cannot rename " + tmp.string() + ": " + ec.message());
}

// The ack and the chunks may come in either order (the tower queues the chunks before it
// answers), so both are read from one stream of messages.
struct FetchWait {
    std::string ack_topic;
    std::string image_id;
    CommandId command_id;
    std::optional<ChunkAssembly> assembly;
    bool acked = false;

    /// True when the file is complete. Throws CtlError when the tower refused.
    bool take(const Message& m, const Options& o) {
        if (m.topic == ack_topic) {
            const auto ack = parse_ack(m.payload);
            if (!ack || ack->id != command_id) return false;
            if (!ack->ok)
                throw CtlError(kExRefused, "fetch refused by tower " + o.tower + ": " + ack->error);
            acked = true;
            return false;
        }
        auto parsed = parse_chunk(m.payload);
        const auto* chunk = std::get_if<ImageChunk>(&parsed);
        if (!chunk || chunk->header.id != image_id) return false;
        if (!assembly) assembly.emplace(chunk->header);
        assembly->take(*chunk);
        return assembly->complete();
    }
};

}  // namespace

int run_fetch(const Options& o, Client& client) {
    const op::Fetch request = checked_request(o);
    ImageId id = *parse_stored_file(request.file);
    id.tower = o.tower;
    FetchWait wait{
        topic_for(o.tower, "CommandAck"), id.text(), CommandId{fresh_command_id()}, {}, false};
    client.subscribe(topic_for(o.tower, "Image/" + id.camera));
    client.subscribe(wait.ack_topic);
    client.publish(topic_for(o.tower, "Command"),
                   command_json(request, wait.command_id, unix_now_ms()));
    const auto timeout = ms_from_seconds(o.timeout_s);
    bool complete = false;
    while (!complete) {  // the timeout runs from the last message that brought progress
        const auto m = client.next([](const Message&) { return true; }, timeout);
        if (!m) {
            throw CtlError(
                kExTimeout,
                std::string(wait.acked ? "the chunks of " + request.file + " stopped coming"
                                       : "no CommandAck from tower " + o.tower) +
                    " within " + std::to_string(o.timeout_s) + " s");
        }
        complete = wait.take(*m, o);
    }
    const ChunkAssembly::File file = wait.assembly->assemble();
    if (!file.error.empty())
        throw CtlError(kExRefused, "fetch: " + request.file + " did not check out: " + file.error);
    const std::filesystem::path out = o.output.empty()
                                          ? std::filesystem::path(request.file).filename()
                                          : std::filesystem::path(o.output);
    write_atomically(out, file.bytes);
    std::cout << "fetch: " << request.file << ": " << file.bytes.size() << " bytes, sha256 "
              << wait.assembly->layout().sha256 << " ok, written to " << out.string() << std::endl;
    return kExOk;
}

}  // namespace fg::ctl
