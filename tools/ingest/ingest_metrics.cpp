#include "ingest_metrics.hpp"

namespace fg::ingest {
namespace {

std::string escape(const std::string& v) {
    std::string out;
    for (const char c : v) {
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        if (c == '\\' || c == '"') out += '\\';
        out += c;
    }
    return out;
}

void family(std::string& out, const std::string& name, const char* type, const char* help,
            std::uint64_t v, const std::string& labels) {
    const std::string full = "firegimbal_ingest_" + name;
    out += "# HELP " + full + " " + help + "\n# TYPE " + full + " " + type + "\n";
    out += full + "{" + labels + "} " + std::to_string(v) + "\n";
}

}  // namespace

CounterValues Counters::snapshot() const {
    return CounterValues{images_archived.load(), bytes_archived.load(), chunks_received.load(),
                         chunks_rejected.load(), duplicates.load(),     hash_failures.load(),
                         fetches_sent.load(),    files_given_up.load(), listings_sent.load(),
                         caught_up.load(),       staged_files.load()};
}

std::string prometheus_text(const CounterValues& c, const std::string& worker) {
    const std::string l = "worker=\"" + escape(worker) + "\"";
    std::string out;
    auto counter = [&](const char* name, const char* help, std::uint64_t v) {
        family(out, std::string(name) + "_total", "counter", help, v, l);
    };
    counter("images_archived", "Images written to the archive, hash checked.", c.images_archived);
    counter("bytes_archived", "Bytes of the images written to the archive.", c.bytes_archived);
    counter("chunks_received", "Image chunks staged on disk.", c.chunks_received);
    counter("chunks_rejected", "Image chunks and CamEvents refused: bad header or topic.",
            c.chunks_rejected);
    counter("duplicates", "Chunks already staged, or of an image already archived.", c.duplicates);
    counter("hash_failures", "Assembled files whose SHA-256 or tiling was wrong (fetched again).",
            c.hash_failures);
    counter("fetches_sent", "fetch Commands sent to towers for missing chunks.", c.fetches_sent);
    counter("files_given_up", "Images given up after every fetch attempt.", c.files_given_up);
    counter("listings_sent", "files Commands sent to towers to catch up.", c.listings_sent);
    counter("caught_up", "Images a tower listed that had not arrived (then fetched).", c.caught_up);
    family(out, "staged_files", "gauge", "Images being staged (at the last scan).", c.staged_files,
           l);
    return out;
}

}  // namespace fg::ingest
