#include "tools/soak/descriptor_census.hpp"

#include <algorithm>
#include <iterator>
#include <map>

namespace fg::soak {

std::string descriptor_kind(std::string_view link_target) {
    for (const std::string_view kind : {"socket:[", "pipe:["})
        if (link_target.starts_with(kind)) return std::string(kind.substr(0, kind.size() - 2));
    return std::string(link_target);
}

std::string descriptors_beyond(std::vector<std::string> base, std::vector<std::string> later) {
    std::sort(base.begin(), base.end());
    std::sort(later.begin(), later.end());
    std::vector<std::string> extra;
    std::set_difference(later.begin(), later.end(), base.begin(), base.end(),
                        std::back_inserter(extra));
    std::map<std::string, int> counted;
    for (const auto& e : extra)
        ++counted[e];
    std::string out;
    for (const auto& [kind, n] : counted) {
        if (!out.empty()) out += ", ";
        out += kind + (n > 1 ? " x" + std::to_string(n) : "");
    }
    return out;
}

}  // namespace fg::soak
