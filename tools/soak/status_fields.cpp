#include "tools/soak/status_fields.hpp"

namespace fg::soak {

const nlohmann::json* object_field(const nlohmann::json* j, const std::string& key) {
    if (!j || !j->is_object()) return nullptr;
    const auto v = j->find(key);
    return v != j->end() && v->is_object() ? &*v : nullptr;
}

std::int64_t integer_field(const nlohmann::json* j, const std::string& key) {
    if (!j || !j->is_object()) return 0;
    const auto v = j->find(key);
    return v != j->end() && v->is_number_integer() ? v->get<std::int64_t>() : 0;
}

}  // namespace fg::soak
