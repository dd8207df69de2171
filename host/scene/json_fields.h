#pragma once
// Checked reading of a JSON document: every value knows its path ("grooms[1].procedural.count")
// and the file it came from, so each error reads "scene.json: camera.fov: must be in (0, 180),
// got 0". JsonObject rejects fields it does not know, suggesting the nearest known name.
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fg::scene {

struct Range {
    double lo, hi;
    bool lo_open = false, hi_open = false;
    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string text() const; // "[0, 180]", "(0, 180)"
};

inline constexpr Range kAnyFinite{-1e30, 1e30};
inline constexpr Range kNonNegative{0, 1e30};
inline constexpr Range kPositive{0, 1e30, true, false};
inline constexpr Range kUnit{0, 1};

class JsonValue {
public:
    JsonValue(const nlohmann::json& v, std::string path, const std::string& source)
        : v_(&v), path_(std::move(path)), source_(&source) {}

    const nlohmann::json& json() const { return *v_; }
    const std::string& path() const { return path_; }
    const std::string& source() const { return *source_; }
    [[noreturn]] void fail(const std::string& problem) const;

    double number(Range r = kAnyFinite) const;
    int64_t integer(int64_t lo, int64_t hi) const;
    bool boolean() const;
    std::string string() const;
    // One of `options`; else "must be one of 'a', 'b', got 'c'" (with a suggestion when close).
    std::string choice(std::initializer_list<std::string_view> options) const;
    std::string choice(std::span<const std::string_view> options) const;
    glm::vec3 vec3(Range r = kAnyFinite) const;
    glm::vec3 unit_vec3() const; // any non-zero vector, normalized
    glm::vec2 vec2(Range r = kAnyFinite) const;
    std::size_t array_size(std::size_t min, std::size_t max) const; // must be an array
    JsonValue element(std::size_t i) const;
    bool is_null() const { return v_->is_null(); }
    bool is_string() const { return v_->is_string(); }
    bool is_number() const { return v_->is_number(); }
    bool is_array() const { return v_->is_array(); }

private:
    const nlohmann::json* v_;
    std::string path_;
    const std::string* source_;
};

class JsonObject {
public:
    // `value` must be an object whose keys are all in `known`.
    JsonObject(const JsonValue& value, std::initializer_list<std::string_view> known);
    JsonObject(const JsonValue& value, std::span<const std::string_view> known);

    bool has(std::string_view key) const;
    JsonValue get(std::string_view key) const; // must be present
    std::optional<JsonValue> find(std::string_view key) const;
    [[noreturn]] void fail(std::string_view key, const std::string& problem) const;
    [[noreturn]] void fail(const std::string& problem) const { value_.fail(problem); }
    const std::string& path() const { return value_.path(); }
    JsonObject object(std::string_view key, std::initializer_list<std::string_view> known) const;

    // Optional fields with defaults.
    double number(std::string_view key, double def, Range r = kAnyFinite) const;
    int64_t integer(std::string_view key, int64_t def, int64_t lo, int64_t hi) const;
    bool boolean(std::string_view key, bool def) const;
    std::string string(std::string_view key, std::string def) const;
    std::string choice(std::string_view key, std::string def,
                       std::initializer_list<std::string_view> options) const;
    glm::vec3 vec3(std::string_view key, glm::vec3 def, Range r = kAnyFinite) const;

private:
    JsonValue value_;
};

// A path field: a non-empty string, resolved against `base` when relative.
std::filesystem::path resolve_path(const JsonValue& v, const std::filesystem::path& base);

// Parses `text` (a whole document) and rejects duplicate keys; throws InputError
// "<source>: line L, column C: ..." on a syntax error.
nlohmann::json parse_json_document(std::string_view text, const std::string& source);

} // namespace fg::scene
