// describe_keys(): the --help table, generated from the key table so it
// cannot drift from what the parser accepts.
#include "core/config_keys.hpp"
#include "core/config_parser.hpp"

namespace fg {

namespace {

template <class Spec>
void describe(std::string& out, const Spec& k) {
    out += "  " + k.key + " = " + k.default_text + "\n      " + k.doc + "; ";
    if (!k.unit.empty()) out += "unit " + k.unit + ", ";
    out += k.allowed + "\n";
}

}  // namespace

std::string describe_keys() {
    std::string out = "Configuration keys (defaults < --config file < --set SECTION.KEY=VALUE):\n";
    std::string section;
    for (const auto& k : config::global_keys()) {
        if (k.section != section) out += "[" + (section = k.section) + "]\n";
        describe(out, k);
    }
    out += "[camera.NAME]  NAME: [A-Za-z0-9_-]{1,16}, at most 4 sections, in file order\n";
    for (const auto& k : config::camera_keys())
        describe(out, k);
    return out;
}

}  // namespace fg
