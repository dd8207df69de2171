#include "scene/json_fields.h"

#include "core/error.h"
#include "scene/closest_name.h"

#include <cmath>
#include <cstdio>
#include <unordered_set>

namespace fg::scene {
namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string type_name(const nlohmann::json& v) {
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_boolean()) return "a boolean";
    if (v.is_array()) return "an array";
    if (v.is_object()) return "an object";
    return "null";
}

std::string shown(const nlohmann::json& v) {
    std::string s = v.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

std::string child(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
}

} // namespace

std::string Range::text() const {
    return std::string(lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
}

void JsonValue::fail(const std::string& problem) const {
    throw InputError(*source_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " +
                     problem);
}

double JsonValue::number(Range r) const {
    if (!v_->is_number()) fail("must be a number, got " + type_name(*v_));
    const double d = v_->get<double>();
    if (!std::isfinite(d)) fail("must be finite");
    if (!r.contains(d)) fail("must be in " + r.text() + ", got " + num(d));
    return d;
}

int64_t JsonValue::integer(int64_t lo, int64_t hi) const {
    if (!v_->is_number()) fail("must be an integer, got " + type_name(*v_));
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (v_->is_number_float()) {
        const double d = v_->get<double>();
        if (!std::isfinite(d) || d != std::floor(d)) fail("must be an integer, got " + shown(*v_));
        if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
            fail("must be in " + range + ", got " + shown(*v_));
        return static_cast<int64_t>(d);
    }
    if (v_->is_number_unsigned()) {
        const uint64_t u = v_->get<uint64_t>();
        if (hi < 0 || u > static_cast<uint64_t>(hi) || (lo > 0 && u < static_cast<uint64_t>(lo)))
            fail("must be in " + range + ", got " + shown(*v_));
        return static_cast<int64_t>(u);
    }
    const int64_t i = v_->get<int64_t>();
    if (i < lo || i > hi) fail("must be in " + range + ", got " + shown(*v_));
    return i;
}

bool JsonValue::boolean() const {
    if (!v_->is_boolean()) fail("must be true or false, got " + type_name(*v_));
    return v_->get<bool>();
}

std::string JsonValue::string() const {
    if (!v_->is_string()) fail("must be a string, got " + type_name(*v_));
    return v_->get<std::string>();
}

std::string JsonValue::choice(std::initializer_list<std::string_view> options) const {
    return choice(std::span<const std::string_view>(options.begin(), options.size()));
}

std::string JsonValue::choice(std::span<const std::string_view> options) const {
    const std::string s = string();
    for (std::string_view o : options)
        if (s == o) return s;
    std::string msg = "must be one of ";
    std::size_t i = 0;
    for (std::string_view o : options) msg += (i++ ? ", '" : "'") + std::string(o) + "'";
    msg += ", got '" + s + "'";
    if (auto near = closest_name(s, options)) msg += "; did you mean '" + *near + "'?";
    fail(msg);
}

std::size_t JsonValue::array_size(std::size_t min, std::size_t max) const {
    if (!v_->is_array()) fail("must be an array, got " + type_name(*v_));
    const std::size_t n = v_->size();
    if (n < min || n > max)
        fail(min == max ? "must have " + std::to_string(min) + " elements, got " + std::to_string(n)
                        : "must have " + std::to_string(min) + " to " + std::to_string(max) +
                              " elements, got " + std::to_string(n));
    return n;
}

JsonValue JsonValue::element(std::size_t i) const {
    return JsonValue((*v_)[i], path_ + "[" + std::to_string(i) + "]", *source_);
}

glm::vec3 JsonValue::vec3(Range r) const {
    array_size(3, 3);
    return {static_cast<float>(element(0).number(r)), static_cast<float>(element(1).number(r)),
            static_cast<float>(element(2).number(r))};
}

glm::vec3 JsonValue::unit_vec3() const {
    const glm::vec3 v = vec3();
    const float len = glm::length(v);
    if (!(len > 1e-20f) || !std::isfinite(len)) fail("must be a non-zero vector");
    return v / len;
}

glm::vec2 JsonValue::vec2(Range r) const {
    array_size(2, 2);
    return {static_cast<float>(element(0).number(r)), static_cast<float>(element(1).number(r))};
}

JsonObject::JsonObject(const JsonValue& value, std::initializer_list<std::string_view> known)
    : JsonObject(value, std::span<const std::string_view>(known.begin(), known.size())) {}

JsonObject::JsonObject(const JsonValue& value, std::span<const std::string_view> names)
    : value_(value) {
    if (!value.json().is_object()) value.fail("must be an object, got " + type_name(value.json()));
    for (const auto& item : value.json().items()) {
        bool ok = false;
        for (std::string_view k : names) ok = ok || item.key() == k;
        if (!ok)
            JsonValue(item.value(), child(value.path(), item.key()), value.source())
                .fail(unknown_name_message("field", item.key(), names));
    }
}

bool JsonObject::has(std::string_view key) const {
    return value_.json().contains(key);
}

std::optional<JsonValue> JsonObject::find(std::string_view key) const {
    auto it = value_.json().find(key);
    if (it == value_.json().end()) return std::nullopt;
    return JsonValue(*it, child(value_.path(), key), value_.source());
}

JsonValue JsonObject::get(std::string_view key) const {
    if (auto v = find(key)) return *v;
    fail(key, "missing (required)");
}

void JsonObject::fail(std::string_view key, const std::string& problem) const {
    throw InputError(value_.source() + ": " + child(value_.path(), key) + ": " + problem);
}

JsonObject JsonObject::object(std::string_view key, std::initializer_list<std::string_view> known) const {
    return JsonObject(get(key), known);
}

double JsonObject::number(std::string_view key, double def, Range r) const {
    auto v = find(key);
    return v ? v->number(r) : def;
}

int64_t JsonObject::integer(std::string_view key, int64_t def, int64_t lo, int64_t hi) const {
    auto v = find(key);
    return v ? v->integer(lo, hi) : def;
}

bool JsonObject::boolean(std::string_view key, bool def) const {
    auto v = find(key);
    return v ? v->boolean() : def;
}

std::string JsonObject::string(std::string_view key, std::string def) const {
    auto v = find(key);
    return v ? v->string() : def;
}

std::string JsonObject::choice(std::string_view key, std::string def,
                               std::initializer_list<std::string_view> options) const {
    auto v = find(key);
    return v ? v->choice(options) : def;
}

glm::vec3 JsonObject::vec3(std::string_view key, glm::vec3 def, Range r) const {
    auto v = find(key);
    return v ? v->vec3(r) : def;
}

std::filesystem::path resolve_path(const JsonValue& v, const std::filesystem::path& base) {
    const std::string s = v.string();
    if (s.empty()) v.fail("must be a file path, got an empty string");
    if (s.find('\0') != std::string::npos) v.fail("must not contain a NUL character");
    const std::filesystem::path p(s);
    return p.is_absolute() ? p : base / p;
}

nlohmann::json parse_json_document(std::string_view text, const std::string& source) {
    // Duplicate keys: nlohmann keeps the last silently; a scene with two "fov" is a mistake.
    // One set of seen keys per open object, kept by the parser callback.
    std::vector<std::unordered_set<std::string>> open;
    std::string duplicate;
    auto callback = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        if (event == E::object_start) open.emplace_back();
        else if (event == E::object_end && !open.empty()) open.pop_back();
        else if (event == E::key && !open.empty() && duplicate.empty() &&
                 !open.back().insert(parsed.get<std::string>()).second)
            duplicate = parsed.get<std::string>();
        return true;
    };
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.begin(), text.end(), callback, true, false);
    } catch (const nlohmann::json::parse_error& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ...".
        std::string what = e.what();
        const std::size_t at = what.find("at line ");
        throw InputError(source + ": " + (at == std::string::npos ? what : what.substr(at + 3)));
    } catch (const nlohmann::json::exception& e) {
        // A number too large for a double ("number overflow parsing '1e400'").
        std::string what = e.what();
        const std::size_t at = what.find("] ");
        throw InputError(source + ": " + (at == std::string::npos ? what : what.substr(at + 2)));
    }
    if (!duplicate.empty())
        throw InputError(source + ": the key '" + duplicate + "' appears twice in one object");
    return doc;
}

} // namespace fg::scene
