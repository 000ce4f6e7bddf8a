#pragma once
// Builders for the kinds of config key (integer, number, text, name, choice,
// URI list). Each returns a KeySpec whose setter checks the value and whose
// `allowed` text is what the error message and the docs say. Defaults are read
// from a default-constructed target, so --help cannot drift from config.hpp.

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/config_keys.hpp"
#include "core/config_values.hpp"

namespace fg::config {

/// The descriptive half of a key: where it lives and what it means.
struct KeyMeta {
    std::string section;
    std::string key;
    std::string unit;
    std::string doc;
};

template <class T, class F>
using FieldOf = std::remove_reference_t<std::invoke_result_t<F, T&>>;

template <class T>
KeySpec<T> make_spec(KeyMeta m, std::string allowed, std::string default_text) {
    return KeySpec<T>{std::move(m.section),
                      std::move(m.key),
                      std::move(m.unit),
                      std::move(allowed),
                      std::move(default_text),
                      std::move(m.doc),
                      {}};
}

/// An integer in [lo, hi], stored in an int or uint32_t field.
template <class T, class F>
KeySpec<T> int_key(KeyMeta m, long long lo, long long hi, F field) {
    T defaults{};
    auto spec = make_spec<T>(std::move(m), "an integer in " + Range{double(lo), double(hi)}.text(),
                             std::to_string(field(defaults)));
    spec.set = [=, allowed = spec.allowed](T& t, std::string_view v) -> std::optional<std::string> {
        auto n = parse_integer(v);
        if (!n || *n < lo || *n > hi) return "must be " + allowed;
        field(t) = static_cast<FieldOf<T, F>>(*n);
        return std::nullopt;
    };
    return spec;
}

/// An integer from a fixed list (serial baud rates).
template <class T, class F>
KeySpec<T> int_choice_key(KeyMeta m, std::vector<long long> choices, F field) {
    T defaults{};
    std::string allowed = "one of";
    for (auto c : choices)
        allowed += (c == choices.front() ? " " : ", ") + std::to_string(c);
    auto spec = make_spec<T>(std::move(m), allowed, std::to_string(field(defaults)));
    spec.set = [=](T& t, std::string_view v) -> std::optional<std::string> {
        auto n = parse_integer(v);
        if (!n || std::find(choices.begin(), choices.end(), *n) == choices.end())
            return "must be " + allowed;
        field(t) = static_cast<FieldOf<T, F>>(*n);
        return std::nullopt;
    };
    return spec;
}

/// A finite decimal number in `range`, stored in a double.
template <class T, class F>
KeySpec<T> num_key(KeyMeta m, Range range, F field) {
    T defaults{};
    auto spec =
        make_spec<T>(std::move(m), "a number in " + range.text(), format_number(field(defaults)));
    spec.set = [=, allowed = spec.allowed](T& t, std::string_view v) -> std::optional<std::string> {
        auto x = parse_number(v);
        if (!x || !range.contains(*x)) return "must be " + allowed;
        field(t) = *x;
        return std::nullopt;
    };
    return spec;
}

/// Like num_key for a std::optional<double>; an empty value leaves it unset.
template <class T, class F>
KeySpec<T> optional_num_key(KeyMeta m, Range range, F field) {
    auto spec =
        make_spec<T>(std::move(m), "a number in " + range.text() + " or empty (unset)", "unset");
    spec.set = [=, allowed = spec.allowed](T& t, std::string_view v) -> std::optional<std::string> {
        if (v.empty()) {
            field(t).reset();
            return std::nullopt;
        }
        auto x = parse_number(v);
        if (!x || !range.contains(*x)) return "must be " + allowed;
        field(t) = *x;
        return std::nullopt;
    };
    return spec;
}

/// Free text (paths, user names); `required` rejects an empty value.
template <class T, class F>
KeySpec<T> text_key(KeyMeta m, bool required, F field, std::string default_text = {}) {
    T defaults{};
    if (default_text.empty()) default_text = field(defaults).empty() ? "empty" : field(defaults);
    auto spec = make_spec<T>(std::move(m), required ? "a non-empty text" : "any text, may be empty",
                             std::move(default_text));
    spec.set = [=, allowed = spec.allowed](T& t, std::string_view v) -> std::optional<std::string> {
        if (required && v.empty()) return "must be " + allowed;
        field(t) = std::string(v);
        return std::nullopt;
    };
    return spec;
}

/// A name that becomes a topic or path segment: [A-Za-z0-9_-]{1,max_len}.
template <class T, class F>
KeySpec<T> name_key(KeyMeta m, std::size_t max_len, F field) {
    T defaults{};
    auto spec = make_spec<T>(std::move(m), "[A-Za-z0-9_-]{1," + std::to_string(max_len) + "}",
                             field(defaults));
    spec.set = [=, allowed = spec.allowed](T& t, std::string_view v) -> std::optional<std::string> {
        if (!is_name(v, max_len)) return "must match " + allowed + " (no spaces, / + # or dots)";
        field(t) = std::string(v);
        return std::nullopt;
    };
    return spec;
}

/// One of a few words (case-insensitive), mapped to an enum value.
template <class T, class E, class F>
KeySpec<T> enum_key(KeyMeta m, std::vector<std::pair<std::string, E>> words, F field,
                    std::string default_text) {
    std::string allowed = "one of";
    for (const auto& w : words)
        allowed += (&w == &words.front() ? " " : ", ") + w.first;
    auto spec = make_spec<T>(std::move(m), allowed, std::move(default_text));
    spec.set = [=](T& t, std::string_view v) -> std::optional<std::string> {
        for (const auto& [word, value] : words) {
            if (iequals(v, word)) {
                field(t) = value;
                return std::nullopt;
            }
        }
        return "must be " + allowed;
    };
    return spec;
}

/// One or more broker URIs separated by commas and/or spaces.
template <class T, class F>
KeySpec<T> uri_list_key(KeyMeta m, F field) {
    T defaults{};
    std::string default_text;
    for (const auto& u : field(defaults))
        default_text += (default_text.empty() ? "" : ", ") + u;
    auto spec = make_spec<T>(std::move(m),
                             "one or more scheme://host:port URIs (tcp, ssl, ws, wss, mqtt, mqtts)",
                             default_text);
    spec.set = [=, allowed = spec.allowed](T& t, std::string_view v) -> std::optional<std::string> {
        auto uris = split_list(v);
        if (uris.empty()) return "must be " + allowed;
        for (const auto& u : uris) {
            if (auto problem = uri_problem(u)) return "URI '" + u + "': " + *problem;
        }
        field(t) = std::move(uris);
        return std::nullopt;
    };
    return spec;
}

}  // namespace fg::config
