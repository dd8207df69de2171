#pragma once
// The user's settings described once (issue 13): one descriptor per setting, in one table
// (settings_schema.cpp), from which the scene file's settings sections are read, the
// command-line overrides and their usage listing are made, the stats JSON and the EXR header
// report, the viewer's title and keys step, and against which docs/scene-format.md is tested.
// The defaults are the structs' default member initializers (scene.h), read through the
// descriptor's accessor from a default Scene: never written a second time.
#include "scene/json_fields.h"
#include "scene/scene.h"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

namespace fg::scene {

enum class SettingType {
    Integer,    // uint32_t, in `range` (whole numbers)
    Number,     // float, in `range`
    Boolean,    // bool; on the command line on|off
    Choice,     // an enum, one of `choices`
    Colour,     // glm::vec3, each component in `range`
    AutoNumber, // "auto" or a number in `range` (a bool and a float, or an optional<float>)
    Size,       // glm::uvec2 (WIDTHxHEIGHT), each in `range`
    Switch,     // bool, a command-line flag without a value (on when given)
    Custom,     // read and written by the descriptor's own hooks
};

// One enum name, spelled here only, and the enum's value.
struct ChoiceName {
    std::string_view name;
    int value;
};

// Where a setting lives in a Scene.
struct EnumRef {
    void* field;
    int (*get)(const void*);
    void (*set)(void*, int);
};
struct AutoFloatRef { // "auto": *is_auto true; a number: *is_auto false, *number the value
    bool* is_auto;
    float* number;
};
using SettingRef = std::variant<std::monostate, uint32_t*, float*, bool*, glm::vec3*, glm::uvec2*,
                                EnumRef, AutoFloatRef, std::optional<float>*>;

template <class E>
    requires std::is_enum_v<E>
SettingRef setting_ref(E& e) {
    return EnumRef{&e, [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); },
                   [](void* p, int v) { *static_cast<E*>(p) = static_cast<E>(v); }};
}
inline SettingRef setting_ref(bool& is_auto, float& number) { return AutoFloatRef{&is_auto, &number}; }
template <class T>
    requires(!std::is_enum_v<T>)
SettingRef setting_ref(T& field) {
    return &field;
}

// Which reader asks a hook: the scene file names fields by their JSON key, the command line by
// its flag (and words some messages its own way).
enum class Via { Json, Cli };

// A cross-field rule's verdict: empty `problem` when the values agree. `blame` is the setting the
// message is about (null: the one being read).
struct SettingProblem {
    std::string problem;
    const struct Setting* blame = nullptr;
};

// The viewer's keys for a setting. Keys are GLFW key codes, which for these keys are their
// ASCII characters ('C', ']').
enum class KeyStep {
    None,
    Toggle,     // a Boolean on/off
    Cycle,      // a Choice to the next name (after the last, the first)
    SquareSide, // spp: the side of the square up / down by one (1, 4, 9, ...)
    Double,     // x2 up (from 0: to 1), /2 down
};
struct KeyBinding {
    int key = 0; // 0: none
    bool shift = false;
};
struct ViewKeys {
    KeyStep step = KeyStep::None;
    KeyBinding up, down; // Toggle and Cycle: up only
};

struct Setting {
    std::string_view section; // the scene file's object ("render"); for messages and docs
    std::string_view key;     // in it, "diffuse.theta_min"; empty: not in the scene file
    std::string_view flag;    // the command line's --flag; empty: the scene file only
    SettingType type = SettingType::Number;
    Range range{};            // Integer, Number, Colour, AutoNumber, Size
    std::span<const ChoiceName> choices{};
    std::string_view doc;     // one line: what it does
    SettingRef (*ref)(Scene&) = nullptr;
    std::string_view report;  // the stats JSON's settings key (and the EXR header's, camelCase)
    bool title = false;       // shown in the viewer's title bar
    ViewKeys keys{};
    // Cross-field rules, explicit. `refuse`: checked before the value is read; non-empty: the
    // setting may not be given now (density_scale with a number density). `check`: after the
    // value is set (spp a square, min_points <= max_points); a failing check leaves the command
    // line's scene unchanged.
    std::string (*refuse)(const Scene&, Via) = nullptr;
    SettingProblem (*check)(const Scene&, Via) = nullptr;
    // Custom: reads the field `key` of `o` (maybe absent) into the scene; `base` resolves paths.
    void (*read_json)(const JsonObject& o, std::string_view key, Scene&,
                      const std::filesystem::path& base) = nullptr;
    // Custom and Size: the command line's value into the scene (throws InputError "--flag: ...").
    void (*read_text)(Scene&, std::string_view text) = nullptr;
    std::string_view doc_type, doc_default; // Custom: the docs' type and default columns
};

// The table, in the order of docs/scene-format.md (within a section, the order fields are read).
std::span<const Setting> settings();
// The descriptor with this section and key, or this flag; null when there is none.
const Setting* find_setting(std::string_view section, std::string_view key);
const Setting* find_flag(std::string_view flag);

// The name a reader knows a setting by: "render.min_points" / "max-points" (flag, no dashes).
std::string setting_name(const Setting& s, Via via);

// A setting's current value as text: "4", "2.5", "on"/"off" (Via::Cli) or "true"/"false",
// "cone-shell", "auto", "[0.35, 0.22, 0.12]", "640x480"; the default: on a default Scene.
std::string value_text(const Setting& s, const Scene& sc, Via via = Via::Cli);
std::string default_text(const Setting& s, Via via = Via::Cli);
// A number as value_text writes it (printf's %g).
std::string number_text(double v);
// Its range as the docs and the usage write it: "[1, 256]", "(0, 100000]", "cone-shell|kajiya-kay".
std::string range_text(const Setting& s);
// The type word of the docs' tables: "integer", "number", "boolean", "string", "[r, g, b]", ...
std::string doc_type(const Setting& s);

// What the stats JSON and the EXR header write: a number, a boolean or a name; "auto" or a number.
nlohmann::json report_value(const Setting& s, const Scene& sc);

// The value of a Choice setting as its name.
std::string_view choice_name(const Setting& s, const Scene& sc);

} // namespace fg::scene
