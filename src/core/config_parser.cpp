#include "core/config_parser.hpp"

#include <ini.h>

#include <cstring>
#include <map>
#include <optional>

#include "core/config_apply.hpp"
#include "core/text.hpp"

namespace fg {

namespace {

using config::apply_value;
using config::ensure_section;
using config::section_problem;

// Cuts an inline "#" comment (inih itself only knows inline ";"); like inih's
// rule for ';', the '#' must follow whitespace so "a#b" stays a value.
std::string_view cut_hash_comment(std::string_view s) {
    for (std::size_t i = 1; i < s.size(); ++i)
        if (s[i] == '#' && is_ascii_space(s[i - 1])) return s.substr(0, i);
    return s;
}

// Where each section and key came from, so cross-field errors can name a line.
using Provenance = ConfigOrigins;

std::string key_id(std::string_view section, std::string_view key) {
    return std::string(section) + "." + std::string(key);
}

// One run of ini_parse_stream over a string. The reader hands inih one line
// at a time (counting lines, since Debian's inih has INI_HANDLER_LINENO = 0)
// and sees section headers first, so empty sections still count.
class IniRun {
  public:
    IniRun(std::string_view text, std::string_view source) : text_(text), source_(source) {}

    Config run(Provenance& prov);

  private:
    static char* read(char* buf, int size, void* self);
    static int entry(void* self, const char* section, const char* key, const char* value);

    std::string_view next_line();
    void on_header(std::string_view line);
    void on_entry(std::string_view key, std::string_view value);
    void fail(std::string message);
    std::string where() const { return std::string(source_) + ":" + std::to_string(line_no_); }
    [[noreturn]] void throw_malformed(int line) const;

    std::string_view text_;
    std::string_view source_;
    std::size_t pos_ = 0;
    int line_no_ = 0;
    std::vector<std::string> raw_;  // every line as written, for messages
    Config cfg_;
    std::string section_;                  // current section as the reader saw it
    bool section_ok_ = false;              // false before the first header or after a bad one
    std::map<std::string, int> sections_;  // section -> line of its header
    std::map<std::string, int> keys_;      // key_id -> line where it was set
    std::optional<std::pair<int, std::string>> error_;  // the first problem found
};

std::string_view IniRun::next_line() {
    auto end = text_.find('\n', pos_);
    auto line =
        text_.substr(pos_, end == std::string_view::npos ? std::string_view::npos : end - pos_);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++line_no_;
    if (line.ends_with('\r')) line.remove_suffix(1);
    raw_.emplace_back(line);
    if (line_no_ == 1 && line.starts_with("\xEF\xBB\xBF")) line.remove_prefix(3);
    // Leading whitespace would make inih treat the line as a multi-line continuation.
    return cut_hash_comment(trim(line));
}

char* IniRun::read(char* buf, int size, void* self) {
    auto* run = static_cast<IniRun*>(self);
    if (run->pos_ >= run->text_.size()) return nullptr;
    auto line = run->next_line();
    if (line.size() + 2 > static_cast<std::size_t>(size)) {  // inih would split it silently
        run->fail(run->where() + ": line is longer than " + std::to_string(size - 3) +
                  " characters");
        line = {};
    }
    if (line.starts_with('[')) run->on_header(line);
    if (!line.empty()) std::memcpy(buf, line.data(), line.size());  // data() may be null
    buf[line.size()] = '\n';
    buf[line.size() + 1] = '\0';
    return buf;
}

int IniRun::entry(void* self, const char* /*section*/, const char* key, const char* value) {
    static_cast<IniRun*>(self)->on_entry(key, value ? value : "");
    return 1;  // errors are kept in error_ with their own line; inih's count is for malformed lines
}

void IniRun::fail(std::string message) {
    if (!error_) error_.emplace(line_no_, std::move(message));
}

void IniRun::on_header(std::string_view line) {
    auto close = line.find(']');
    if (close == std::string_view::npos) return;  // inih reports the malformed line
    section_ = std::string(trim(line.substr(1, close - 1)));
    section_ok_ = false;
    if (auto first = sections_.find(section_); first != sections_.end())
        return fail(where() + ": duplicate section [" + section_ + "] (first on line " +
                    std::to_string(first->second) + ")");
    sections_.emplace(section_, line_no_);
    if (auto problem = section_problem(cfg_, section_)) return fail(where() + ": " + *problem);
    ensure_section(cfg_, section_);
    section_ok_ = true;
}

void IniRun::on_entry(std::string_view key, std::string_view value) {
    std::string prefix =
        where() + ": [" + section_ + "] " + std::string(key) + " = '" + std::string(value) + "': ";
    if (section_.empty())
        return fail(where() + ": " + std::string(key) +
                    " is outside any section: put it under a [section] header");
    if (!section_ok_) return;  // the header's problem is already recorded
    if (key.empty()) return fail(where() + ": missing key name before '='");
    auto id = key_id(section_, key);
    if (auto first = keys_.find(id); first != keys_.end())
        return fail(prefix + "duplicate key (first set on line " + std::to_string(first->second) +
                    ")");
    keys_.emplace(id, line_no_);
    if (auto problem = apply_value(cfg_, section_, key, value)) fail(prefix + *problem);
}

void IniRun::throw_malformed(int line) const {
    const std::string& text = raw_.at(static_cast<std::size_t>(line - 1));
    std::string what = trim(text).starts_with('[')
                           ? "a section header needs a closing ']'"
                           : "expected 'key = value', '[section]' or a comment";
    throw ConfigError(std::string(source_) + ":" + std::to_string(line) + ": malformed line '" +
                      text + "': " + what);
}

Config IniRun::run(Provenance& prov) {
    int rc = ini_parse_stream(&IniRun::read, this, &IniRun::entry, this);
    if (rc == -2) throw ConfigError(std::string(source_) + ": out of memory while parsing");
    if (error_ && (rc <= 0 || error_->first <= rc)) throw ConfigError(error_->second);
    if (rc > 0) throw_malformed(rc);
    for (const auto* seen : {&sections_, &keys_})
        for (const auto& [id, line] : *seen)
            prov[id] = std::string(source_) + ":" + std::to_string(line);
    return std::move(cfg_);
}

void apply_override(Config& c, const std::string& text, Provenance& prov) {
    std::string prefix = "--set " + text + ": ";
    auto eq = text.find('=');
    auto lhs = trim(std::string_view(text).substr(0, eq));
    auto dot = lhs.rfind('.');
    if (eq == std::string::npos || dot == std::string_view::npos || dot == 0 ||
        dot + 1 == lhs.size())
        throw ConfigError(prefix +
                          "expected SECTION.KEY=VALUE, e.g. capture.settle_frames=3 or "
                          "camera.RGB.backend=sim");
    auto section = lhs.substr(0, dot);
    auto key = lhs.substr(dot + 1);
    if (auto problem = section_problem(c, section)) throw ConfigError(prefix + *problem);
    if (auto problem = apply_value(c, section, key, trim(std::string_view(text).substr(eq + 1))))
        throw ConfigError(prefix + *problem);
    prov[key_id(section, key)] = "--set " + text;
    prov.try_emplace(std::string(section), "--set " + text);
}

}  // namespace

LoadedConfig load_config(std::string_view text, std::string_view source,
                         const std::vector<std::string>& overrides) {
    LoadedConfig out;
    out.source = std::string(source);
    out.config = IniRun(text, source).run(out.origins);
    for (const auto& o : overrides)
        apply_override(out.config, o, out.origins);
    out.config.mqtt.client_id = effective_client_id(out.config);
    return out;
}

Config parse_config(std::string_view text, std::string_view source,
                    const std::vector<std::string>& overrides) {
    LoadedConfig loaded = load_config(text, source, overrides);
    const auto problems = config_problems(loaded.config, RunContext{.sim = true});
    if (!problems.empty())
        throw ConfigError(locate(problems.front(), loaded.origins, loaded.source));
    return std::move(loaded.config);
}

void validate(Config& c) {
    const auto problems = config_problems(c, RunContext{.sim = true});
    if (!problems.empty()) throw ConfigError(problems.front().message);
    c.mqtt.client_id = effective_client_id(c);
}

}  // namespace fg
