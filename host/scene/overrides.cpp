#include "scene/overrides.h"

#include "core/error.h"
#include "scene/closest_name.h"
#include "scene/settings_schema.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace fg::scene {
namespace {

double parse_number(std::string_view key, std::string_view text, Range r) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || !r.contains(v))
        override_error(key, "must be a number in " + r.text(), text);
    return v;
}

bool parse_switch(std::string_view key, std::string_view text) {
    if (text == "on" || text == "true" || text == "1") return true;
    if (text == "off" || text == "false" || text == "0") return false;
    override_error(key, "must be on or off", text);
}

glm::uvec2 parse_size(std::string_view key, std::string_view value, int64_t hi) {
    const std::size_t x = value.find('x');
    if (x == std::string_view::npos) override_error(key, "must be WIDTHxHEIGHT, e.g. 640x480", value);
    int64_t w = 0, h = 0;
    const std::string_view ws = value.substr(0, x), hs = value.substr(x + 1);
    const auto a = std::from_chars(ws.data(), ws.data() + ws.size(), w);
    const auto b = std::from_chars(hs.data(), hs.data() + hs.size(), h);
    if (a.ec != std::errc() || a.ptr != ws.data() + ws.size() || b.ec != std::errc() ||
        b.ptr != hs.data() + hs.size() || w < 1 || h < 1 || w > hi || h > hi)
        override_error(key, "must be WIDTHxHEIGHT with each in [1, " + std::to_string(hi) + "]", value);
    return {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

// Sets *field, then the setting's rule; a broken rule puts the old value back.
template <class V>
void set_checked(const Setting& s, Scene& sc, std::string_view key, V* field, V value) {
    const V old = *field;
    *field = value;
    if (!s.check) return;
    const SettingProblem p = s.check(sc, Via::Cli);
    if (p.problem.empty()) return;
    *field = old;
    throw InputError("--" + std::string(key) + ": " + p.problem);
}

// A refused setting's error: the setting may not be given now (density_scale with a number).
void check_refuse(const Setting& s, const Scene& sc, std::string_view value) {
    if (s.refuse)
        if (const std::string why = s.refuse(sc, Via::Cli); !why.empty())
            override_error(s.flag, why, value);
}

// A value as the command line writes it, for messages.
std::string value_word(const SettingValue& v) {
    if (auto u = std::get_if<uint32_t>(&v)) return std::to_string(*u);
    if (auto f = std::get_if<float>(&v)) return number_text(*f);
    if (auto b = std::get_if<bool>(&v)) return *b ? "on" : "off";
    return std::string(std::get<ChoiceName>(v).name);
}

// The setting's field set to `value` after its range check (the refuse rule already asked).
void set_value(const Setting& s, Scene& sc, const SettingValue& value) {
    const std::string_view key = s.flag;
    const SettingRef r = s.ref(sc);
    if (auto u = std::get_if<uint32_t>(&value)) {
        if (!s.range.contains(*u))
            override_error(key, "must be an integer in " + range_text(s), value_word(value));
        return set_checked(s, sc, key, std::get<uint32_t*>(r), *u);
    }
    if (auto f = std::get_if<float>(&value)) {
        if (!std::isfinite(*f) || !s.range.contains(*f))
            override_error(key, "must be a number in " + s.range.text(), value_word(value));
        return set_checked(s, sc, key, std::get<float*>(r), *f);
    }
    if (auto b = std::get_if<bool>(&value)) return set_checked(s, sc, key, std::get<bool*>(r), *b);
    const EnumRef e = std::get<EnumRef>(r);
    e.set(e.field, std::get<ChoiceName>(value).value);
}

// "volumetric, raytraced or none"
std::string choice_list(const Setting& s) {
    std::string t;
    for (std::size_t i = 0; i < s.choices.size(); ++i)
        t += (i == 0 ? "" : i + 1 == s.choices.size() ? " or " : ", ") + std::string(s.choices[i].name);
    return t;
}

struct Flags {
    std::vector<std::string_view> values, switches;
    Flags() {
        for (const Setting& s : settings())
            if (!s.flag.empty()) (s.type == SettingType::Switch ? switches : values).push_back(s.flag);
    }
};
const Flags& flags() {
    static const Flags f;
    return f;
}

// What the usage shows for the value: "N", "X", "on|off", "a|b", "auto|X", "WxH".
std::string value_word(const Setting& s) {
    switch (s.type) {
    case SettingType::Integer: return "N";
    case SettingType::Number: return "X";
    case SettingType::Boolean: return "on|off";
    case SettingType::Choice: return range_text(s);
    case SettingType::AutoNumber: return "auto|X";
    case SettingType::Size: return "WxH";
    case SettingType::Custom: return doc_type(s) == "integer" ? "N" : "X";
    case SettingType::Colour:
    case SettingType::Switch: break;
    }
    return "";
}

} // namespace

[[noreturn]] void override_error(std::string_view key, const std::string& problem, std::string_view value) {
    throw InputError("--" + std::string(key) + ": " + problem + ", got '" + std::string(value) + "'");
}

int64_t override_integer(std::string_view key, std::string_view text, int64_t lo, int64_t hi) {
    int64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
        override_error(key, "must be an integer in " + range, text);
    return v;
}

std::span<const std::string_view> override_keys() { return flags().values; }
std::span<const std::string_view> switch_keys() { return flags().switches; }

void apply_override(Scene& scene, std::string_view key, std::string_view value) {
    const Setting* s = find_flag(key);
    if (!s)
        throw InputError("--" + std::string(key) + ": " +
                         unknown_name_message("render setting", key, override_keys()));
    check_refuse(*s, scene, value);
    if (s->read_text) return s->read_text(scene, value);
    const SettingRef r = s->ref(scene);
    if (std::holds_alternative<uint32_t*>(r)) {
        set_value(*s, scene,
                  static_cast<uint32_t>(override_integer(key, value, int64_t(s->range.lo), int64_t(s->range.hi))));
    } else if (std::holds_alternative<float*>(r)) {
        set_value(*s, scene, static_cast<float>(parse_number(key, value, s->range)));
    } else if (std::holds_alternative<bool*>(r)) {
        set_value(*s, scene, parse_switch(key, value));
    } else if (auto ps = std::get_if<glm::uvec2*>(&r)) {
        set_checked(*s, scene, key, *ps, parse_size(key, value, int64_t(s->range.hi)));
    } else if (std::holds_alternative<EnumRef>(r)) {
        for (const ChoiceName& c : s->choices)
            if (c.name == value) return set_value(*s, scene, c);
        override_error(key, "must be " + choice_list(*s), value);
    } else if (auto pa = std::get_if<AutoFloatRef>(&r)) {
        if (value == "auto") {
            *pa->is_auto = true;
        } else {
            *pa->number = static_cast<float>(parse_number(key, value, s->range));
            *pa->is_auto = false;
        }
    } else {
        throw InputError("--" + std::string(key) + ": not a command-line setting");
    }
}

void set_setting(Scene& scene, const Setting& s, const SettingValue& value) {
    check_refuse(s, scene, value_word(value));
    set_value(s, scene, value);
}

std::string overrides_usage() {
    // "  --spp N               camera samples per pixel, a square\n"
    // "                        integer in [1, 256], default 4 (scene file: render.spp)\n"
    const std::string indent(24, ' ');
    std::string out;
    for (const Setting& s : settings()) {
        if (s.flag.empty()) continue;
        std::string head = "  --" + std::string(s.flag);
        if (const std::string w = value_word(s); !w.empty()) head += " " + w;
        head = head.size() < indent.size() ? head + std::string(indent.size() - head.size(), ' ')
                                           : head + "\n" + indent;
        std::string what;
        if (s.type == SettingType::Integer || s.type == SettingType::Number ||
            s.type == SettingType::AutoNumber || s.type == SettingType::Size)
            what = (s.type == SettingType::Integer ? "integer in " : "in ") + range_text(s);
        if (s.ref && s.type != SettingType::Switch)
            what += (what.empty() ? "default " : ", default ") + default_text(s);
        if (!s.key.empty())
            what += " (scene file: " + std::string(s.section) + "." + std::string(s.key) + ")";
        out += head + std::string(s.doc) + "\n" + (what.empty() ? "" : indent + what + "\n");
    }
    return out;
}

} // namespace fg::scene
