// SPDX-License-Identifier: MIT
#include "app/catalog.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "util/string_printf.h"

namespace sgl {

namespace {

/// Whether a spec restricts its values to [min, max]. A spec with min >= max (the default
/// 0, 0 included) has no range.
bool hasRange(const ParamSpec& spec) { return spec.min < spec.max; }

/// "0..10" for error messages; %g keeps 0.5 and 1e-06 short.
std::string rangeText(const ParamSpec& spec) {
    if (spec.kind == ParamSpec::Kind::Int)
        return stringPrintf("%lld..%lld", (long long)spec.min, (long long)spec.max);
    return stringPrintf("%g..%g", spec.min, spec.max);
}

std::string joined(const std::vector<std::string>& items) {
    std::string s;
    for (const std::string& item : items) s += (s.empty() ? "" : ", ") + item;
    return s;
}

/// A decimal floating-point number, all of `text`, finite (strtod alone would skip leading
/// spaces and accept "inf", "nan" and hex floats).
bool parseFloat(const std::string& text, double& value) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
    if (text.find_first_of("xXnN") != std::string::npos) return false;  // hex, inf, nan
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && std::isfinite(value);
}

/// A decimal integer with an optional sign, all of `text`.
bool parseInt(std::string_view text, long long& value) {
    const bool plus = !text.empty() && text[0] == '+';
    if (plus) text.remove_prefix(1);
    if (text.empty() || text[0] == '+' || (plus && text[0] == '-')) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

/// true/false and the usual spellings of them.
bool parseBool(const std::string& text, bool& value) {
    std::string t = text;
    for (char& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (t == "true" || t == "1" || t == "on" || t == "yes") {
        value = true;
        return true;
    }
    if (t == "false" || t == "0" || t == "off" || t == "no") {
        value = false;
        return true;
    }
    return false;
}

/// Checks `value` against `spec`; on success returns it in the form the getters read
/// (booleans as "true"/"false", everything else as given).
Result<std::string> validate(const ParamSpec& spec, const std::string& value) {
    const std::string shown = spec.name + "=" + value;
    switch (spec.kind) {
        case ParamSpec::Kind::Float: {
            double v = 0.0;
            if (!parseFloat(value, v))
                return Error(
                    stringPrintf("%s: '%s' is not a number", shown.c_str(), value.c_str()));
            if (hasRange(spec) && (v < spec.min || v > spec.max))
                return Error(
                    stringPrintf("%s: out of range %s", shown.c_str(), rangeText(spec).c_str()));
            return value;
        }
        case ParamSpec::Kind::Int: {
            long long v = 0;
            if (!parseInt(value, v))
                return Error(
                    stringPrintf("%s: '%s' is not an integer", shown.c_str(), value.c_str()));
            if (hasRange(spec) && (double(v) < spec.min || double(v) > spec.max))
                return Error(
                    stringPrintf("%s: out of range %s", shown.c_str(), rangeText(spec).c_str()));
            if (v < -2147483648LL || v > 2147483647LL)
                return Error(stringPrintf("%s: does not fit an int", shown.c_str()));
            return std::to_string(v);
        }
        case ParamSpec::Kind::Bool: {
            bool v = false;
            if (!parseBool(value, v))
                return Error(stringPrintf("%s: '%s' is not true or false (or 1/0, on/off, yes/no)",
                                          shown.c_str(), value.c_str()));
            return std::string(v ? "true" : "false");
        }
        case ParamSpec::Kind::Choice:
            if (std::find(spec.choices.begin(), spec.choices.end(), value) == spec.choices.end())
                return Error(stringPrintf("%s: '%s' is not one of %s", shown.c_str(), value.c_str(),
                                          joined(spec.choices).c_str()));
            return value;
        case ParamSpec::Kind::Text:
            return value;
    }
    UNREACHABLE();
}

}  // namespace

Result<Params> Params::make(std::span<const ParamSpec> specs,
                            const std::vector<std::pair<std::string, std::string>>& sets,
                            double timeSeconds) {
    Params p;
    p.timeSeconds = timeSeconds;
    p.specs_.assign(specs.begin(), specs.end());

    // Defaults first. A bad default is the entry's bug, but reported like bad input so that
    // a new entry fails its tests rather than crashing the gallery.
    for (const ParamSpec& spec : specs) {
        if (p.values_.count(spec.name))
            return Error(stringPrintf("parameter '%s' is declared twice", spec.name.c_str()));
        Result<std::string> v = validate(spec, spec.defaultValue);
        if (!v) return Error("default of " + v.error().message);
        p.values_.emplace(spec.name, std::move(*v));
    }

    // Then the settings, later ones winning.
    for (const auto& [key, value] : sets) {
        const auto spec = std::find_if(specs.begin(), specs.end(),
                                       [&](const ParamSpec& s) { return s.name == key; });
        if (spec == specs.end()) {
            if (specs.empty())
                return Error(stringPrintf("unknown parameter '%s': this one takes no parameters",
                                          key.c_str()));
            std::vector<std::string> names;
            for (const ParamSpec& s : specs) names.push_back(s.name);
            return Error(stringPrintf("unknown parameter '%s'; valid parameters: %s", key.c_str(),
                                      joined(names).c_str()));
        }
        Result<std::string> v = validate(*spec, value);
        if (!v) return v.error();
        p.values_[key] = std::move(*v);
    }
    return p;
}

const ParamSpec& Params::spec(std::string_view key, ParamSpec::Kind kind) const {
    const auto it = std::find_if(specs_.begin(), specs_.end(),
                                 [&](const ParamSpec& s) { return s.name == key; });
    CHECK(it != specs_.end());  // the entry asked for a parameter it does not declare
    const bool textual = kind == ParamSpec::Kind::Text &&
                         (it->kind == ParamSpec::Kind::Text || it->kind == ParamSpec::Kind::Choice);
    CHECK(textual || it->kind == kind);
    return *it;
}

double Params::getFloat(std::string_view key) const {
    const ParamSpec& s = spec(key, ParamSpec::Kind::Float);
    double v = 0.0;
    CHECK(parseFloat(values_.find(s.name)->second, v));  // validated by make()
    return v;
}

int Params::getInt(std::string_view key) const {
    const ParamSpec& s = spec(key, ParamSpec::Kind::Int);
    long long v = 0;
    CHECK(parseInt(values_.find(s.name)->second, v));
    return int(v);
}

bool Params::getBool(std::string_view key) const {
    const ParamSpec& s = spec(key, ParamSpec::Kind::Bool);
    return values_.find(s.name)->second == "true";
}

const std::string& Params::getText(std::string_view key) const {
    const ParamSpec& s = spec(key, ParamSpec::Kind::Text);
    return values_.find(s.name)->second;
}

Result<std::pair<std::string, std::string>> parseSetting(std::string_view text) {
    const std::string shown(text);
    const size_t eq = text.find('=');
    if (eq == std::string_view::npos)
        return Error(stringPrintf("'%s' is not key=value", shown.c_str()));
    const std::string key(text.substr(0, eq));
    if (key.empty()) return Error(stringPrintf("'%s' has no key before '='", shown.c_str()));
    if (key.find_first_of(" \t") != std::string::npos)
        return Error(stringPrintf("'%s': the key has spaces", shown.c_str()));
    return std::pair{key, std::string(text.substr(eq + 1))};
}

std::span<const CatalogEntry> catalog() {
    // Built on first use, once (function-local statics initialise thread-safely).
    static const std::vector<CatalogEntry> all = [] {
        std::vector<CatalogEntry> entries = coreEntries();
        for (std::vector<CatalogEntry> (*section)() : {assignmentEntries, lectureEntries})
            for (CatalogEntry& e : section()) entries.push_back(std::move(e));
        return entries;
    }();
    return all;
}

const CatalogEntry* findEntry(std::string_view name) {
    for (const CatalogEntry& e : catalog())
        if (e.name == name) return &e;
    return nullptr;
}

Result<Image> renderEntry(const CatalogEntry& entry, int width, int height, const Params& params) {
    CHECK(entry.render);
    Result<Framebuffer> fb = Framebuffer::create(width, height, DepthFormat::D24S8);
    if (!fb) return fb.error();
    if (Status s = entry.render(*fb, params); !s) return s.error();
    return fb->readColor();
}

}  // namespace sgl
