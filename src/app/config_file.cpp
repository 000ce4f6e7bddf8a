#include "app/config_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/config_parser.hpp"

namespace fg {

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void fail(const std::string& path, const char* what, int err) {
    throw ConfigError("cannot " + std::string(what) + " config file '" + path +
                      "': " + std::strerror(err));
}

std::string read_all(const std::string& path) {
    FilePtr f(std::fopen(path.c_str(), "rb"));
    if (!f) fail(path, "open", errno);
    std::string text;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0)
        text.append(buf, n);
    // A directory opens fine on Linux and fails here with EISDIR.
    if (std::ferror(f.get())) fail(path, "read", errno);
    return text;
}

}  // namespace

LoadedConfig load_config_file(const std::string& path, const std::vector<std::string>& overrides) {
    return load_config(read_all(path), path, overrides);
}

LoadedConfig default_config(const std::vector<std::string>& overrides) {
    return load_config("", "(built-in defaults)", overrides);
}

}  // namespace fg
