#pragma once
// Start-up reconcile (issue 9, docs/reliability.md): a file saved just before
// a crash, whose CamEvent never reached the journal, is announced now with
// `"recovered": true` (core/unannounced_files.hpp decides which; heading
// kRecoveredHeading, cycle 0, width/height from the file's JPEG XL header).
//
// Threads: the control thread, once, before any camera starts (no file is
// being written while the folders are listed).

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fg {

class BrokerSession;

/// Publishes (through the outbox) a recovered CamEvent per unannounced file under root and
/// records baselines for camera folders the journal does not know (and the baseline 0 for
/// a configured camera without a folder yet). Returns how many it announced.
/// `listing`: camera folder -> file names under root (io/saved_file_scan.hpp), listed once
/// at start-up; `cameras`: the configured cameras' names.
std::size_t announce_unannounced_files(
    BrokerSession& broker, const std::string& tower, const std::filesystem::path& root,
    const std::map<std::string, std::vector<std::string>>& listing,
    const std::vector<std::string>& cameras);

}  // namespace fg
