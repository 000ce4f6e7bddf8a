#pragma once
// firegimbal-ingest's counters and their Prometheus text (exposition format 0.0.4) for
// node_exporter's textfile collector, like the tower's (core/metrics_format): counters
// `firegimbal_ingest_<name>_total`, one gauge, every sample labelled with the worker's
// MQTT client id. docs/ingest.md "Metrics" lists them.
//
// Threads: the counters are atomics, bumped by the message callback and the scan
// thread; snapshot() reads them for the text. Pure otherwise.

#include <atomic>
#include <cstdint>
#include <string>

namespace fg::ingest {

struct CounterValues {
    std::uint64_t images_archived = 0;
    std::uint64_t bytes_archived = 0;
    std::uint64_t chunks_received = 0;
    std::uint64_t chunks_rejected = 0;
    std::uint64_t duplicates = 0;
    std::uint64_t hash_failures = 0;
    std::uint64_t fetches_sent = 0;
    std::uint64_t files_given_up = 0;
    std::uint64_t listings_sent = 0;  ///< `files` Commands (catch_up.hpp)
    std::uint64_t caught_up = 0;      ///< images a listing named that had not come
    std::uint64_t staged_files = 0;   ///< gauge: staging folders at the last scan
};

struct Counters {
    std::atomic<std::uint64_t> images_archived{0};
    std::atomic<std::uint64_t> bytes_archived{0};
    std::atomic<std::uint64_t> chunks_received{0};
    std::atomic<std::uint64_t> chunks_rejected{0};
    std::atomic<std::uint64_t> duplicates{0};
    std::atomic<std::uint64_t> hash_failures{0};
    std::atomic<std::uint64_t> fetches_sent{0};
    std::atomic<std::uint64_t> files_given_up{0};
    std::atomic<std::uint64_t> listings_sent{0};
    std::atomic<std::uint64_t> caught_up{0};
    std::atomic<std::uint64_t> staged_files{0};
    CounterValues snapshot() const;
};

/// The whole file, ending in a newline.
std::string prometheus_text(const CounterValues& c, const std::string& worker);

}  // namespace fg::ingest
