#include "viewer/view_controls.h"

#include "core/error.h"
#include "scene/overrides.h"
#include "scene/settings_schema.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace fg::viewer {

namespace {

// "C", "shift+D", and shift+[ / ] as the braces they type.
std::string key_name(const scene::KeyBinding& k) {
    if (k.shift && k.key == '[') return "{";
    if (k.shift && k.key == ']') return "}";
    return (k.shift ? "shift+" : "") + std::string(1, static_cast<char>(k.key));
}

// "volumetric > raytraced > none"
std::string cycle_text(const scene::Setting& s) {
    std::string t;
    for (const scene::ChoiceName& c : s.choices) t += (t.empty() ? "" : " > ") + std::string(c.name);
    return t;
}

} // namespace

std::string view_keys() {
    std::string out = "keys:\n"
                      "  mouse: left drag orbits, right (or shift+left) drag pans, the wheel zooms\n"
                      "  1..7        show beauty, diffuse, specular, depth, coverage, strand id, cache points\n"
                      "              per pixel (heat map)\n";
    // The settings' keys, from the settings table.
    for (const scene::Setting& s : scene::settings()) {
        const scene::ViewKeys& k = s.keys;
        if (k.step == scene::KeyStep::None) continue;
        std::string keys = key_name(k.up) + (k.down.key ? " / " + key_name(k.down) : "");
        keys.resize(std::max<std::size_t>(keys.size() + 1, 12), ' ');
        std::string what = std::string(s.flag) + " ";
        switch (k.step) {
        case scene::KeyStep::Toggle: what += "on/off"; break;
        case scene::KeyStep::Cycle: what += cycle_text(s); break;
        case scene::KeyStep::SquareSide: what += "up / down (squares: 1, 4, 9, ..)"; break;
        case scene::KeyStep::Double: what += "x2 / /2"; break;
        case scene::KeyStep::None: break;
        }
        out += "  " + keys + what + "\n";
    }
    return out + "  R           reset the camera      P  screenshot: EXR + PNG, and the scene JSON\n"
                 "  H           this list             Q or Esc  close\n";
}

const char* shown_name(Shown s) {
    switch (s) {
    case Shown::Beauty: return "beauty";
    case Shown::Diffuse: return "diffuse";
    case Shown::Specular: return "specular";
    case Shown::Depth: return "depth";
    case Shown::Coverage: return "coverage";
    case Shown::StrandId: return "strand id";
    case Shown::CachePoints: return "cache points";
    }
    return "?";
}

namespace {

// scene::set_setting, with a refused value reported instead of thrown.
unsigned set(scene::Scene& sc, const scene::Setting& s, const scene::SettingValue& value,
             std::string& note) {
    try {
        scene::set_setting(sc, s, value);
    } catch (const InputError& e) {
        note = e.what();
        return kNothing;
    }
    return kSettings;
}

// The value a key press asks for (up or down by the setting's step), from the field itself;
// nullopt: nothing to do.
std::optional<scene::SettingValue> stepped(const scene::Setting& s, scene::Scene& sc, bool up) {
    const scene::SettingRef r = s.ref(sc);
    switch (s.keys.step) {
    case scene::KeyStep::Toggle: return !*std::get<bool*>(r);
    case scene::KeyStep::Cycle: {
        const scene::EnumRef e = std::get<scene::EnumRef>(r);
        const int now = e.get(e.field);
        for (std::size_t i = 0; i < s.choices.size(); ++i)
            if (s.choices[i].value == now) return s.choices[(i + 1) % s.choices.size()];
        return s.choices[0];
    }
    case scene::KeyStep::SquareSide: {
        const long side = std::lround(std::sqrt(double(*std::get<uint32_t*>(r)))) + (up ? 1 : -1);
        if (side < 1) return std::nullopt;
        return uint32_t(side * side);
    }
    case scene::KeyStep::Double: {
        if (auto u = std::get_if<uint32_t*>(&r)) return up ? std::max(1u, **u * 2u) : **u / 2u;
        return *std::get<float*>(r) * (up ? 2.0f : 0.5f);
    }
    case scene::KeyStep::None: break;
    }
    return std::nullopt;
}

} // namespace

unsigned handle_key(int key, int mods, scene::Scene& sc, ViewControls& controls, std::string& note) {
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_7) {
        controls.shown = static_cast<Shown>(key - GLFW_KEY_1);
        return kDisplay;
    }
    // A setting's key (the settings table's; GLFW's codes of these keys are their characters).
    for (const scene::Setting& s : scene::settings()) {
        const scene::ViewKeys& k = s.keys;
        // Shift tells the two directions (or two settings) of one key apart; a key with one
        // direction (C, O, L) works with or without it, as it always has.
        const bool up = k.up.key == key && (k.up.shift == shift || (!k.down.key && !k.up.shift));
        const bool down = k.down.key && k.down.key == key && k.down.shift == shift;
        if (!up && !down) continue;
        const std::optional<scene::SettingValue> value = stepped(s, sc, up);
        return value ? set(sc, s, *value, note) : kNothing;
    }
    switch (key) {
    case GLFW_KEY_R: return kResetCamera | kCamera;
    case GLFW_KEY_P: return kScreenshot;
    case GLFW_KEY_H: return kHelp;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: return kClose;
    default: return kNothing;
    }
}

std::string settings_line(const scene::Scene& sc, const ViewControls& controls) {
    std::string line = shown_name(controls.shown);
    for (const scene::Setting& s : scene::settings())
        if (s.title) line += " | " + std::string(s.flag) + " " + scene::value_text(s, sc);
    return line;
}

} // namespace fg::viewer
