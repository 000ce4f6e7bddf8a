#include "app/startup_check.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <system_error>

namespace fg {

namespace {

namespace fs = std::filesystem;

// Why `dir` cannot be used as a folder the daemon writes into: it, or the
// nearest part of it that exists, must be a writable folder (it is created
// with its missing parents at start-up).
std::optional<std::string> unwritable_folder(const fs::path& dir) {
    std::error_code ec;
    fs::path probe = fs::absolute(dir, ec);
    if (ec) return "cannot be resolved (" + ec.message() + ")";
    while (!fs::exists(probe, ec)) {
        if (ec) return "cannot be inspected (" + ec.message() + ")";
        probe = probe.parent_path();
    }
    if (!fs::is_directory(probe, ec))
        return "cannot create a folder: '" + probe.string() + "' is not a folder";
    if (::access(probe.c_str(), W_OK | X_OK) != 0) {
        return "cannot create or write: '" + probe.string() + "' is not writable (" +
               std::error_code(errno, std::generic_category()).message() + ")";
    }
    return std::nullopt;
}

bool check_folder(const std::string& section, const std::string& key, const std::string& dir,
                  std::vector<ConfigProblem>& out) {
    auto why = unwritable_folder(dir);
    if (why)
        out.push_back({section, key, "[" + section + "] " + key + " = '" + dir + "': " + *why});
    return !why;
}

// The journal left by the last run is read back at start-up (io/outbox_store).
void check_journal(const std::string& dir, std::vector<ConfigProblem>& out) {
    const fs::path journal = fs::path(dir) / "outbox.journal";
    std::error_code ec;
    if (!fs::exists(journal, ec)) return;
    if (fs::is_regular_file(journal, ec) && std::ifstream(journal)) return;
    out.push_back({"mqtt", "outbox_dir",
                   "[mqtt] outbox_dir: outbox journal " + journal.string() + ": cannot be read"});
}

}  // namespace

std::vector<ConfigProblem> filesystem_problems(const Config& c) {
    std::vector<ConfigProblem> out;
    const bool root_ok = check_folder("storage", "root", c.storage.root, out);
    // The outbox folder defaults to a hidden folder in the storage root: when the
    // root is unusable, that one problem is enough.
    if ((root_ok || !c.mqtt.outbox_dir.empty()) &&
        check_folder("mqtt", "outbox_dir", effective_outbox_dir(c), out))
        check_journal(effective_outbox_dir(c), out);
    // Checked once at start-up (a typo fails fast); the link re-reads it on every
    // connect attempt so a corrected or rotated password needs no restart.
    if (!c.mqtt.password_file.empty() && !std::ifstream(c.mqtt.password_file)) {
        out.push_back({"mqtt", "password_file",
                       "[mqtt] password_file = '" + c.mqtt.password_file + "': cannot be read"});
    }
    return out;
}

std::vector<std::string> startup_problems(const LoadedConfig& loaded, const RunContext& run) {
    std::vector<ConfigProblem> all = config_problems(loaded.config, run);
    for (auto& p : filesystem_problems(loaded.config))
        all.push_back(std::move(p));
    std::vector<std::string> out;
    for (const auto& p : all)
        out.push_back(locate(p, loaded.origins, loaded.source));
    return out;
}

}  // namespace fg
