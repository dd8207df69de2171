#pragma once
// What the viewer's keys do. The real GLFW key callback and a --script's `key` action both call
// handle_key, so a scripted run exercises the same code as a person at the keyboard. Render
// settings change the scene (a step of the field itself, set by scene::set_setting with the
// command line's checks), so what the viewer renders is what `furgather render` of the scene
// JSON it prints renders.
#include "scene/scene.h"

#include <cstdint>
#include <string>

namespace fg::viewer {

// The channel shown (the screenshot always writes every channel).
enum class Shown { Beauty, Diffuse, Specular, Depth, Coverage, StrandId, CachePoints };
const char* shown_name(Shown s);

// What a key asks of the viewer loop; bits.
enum Change : unsigned {
    kNothing = 0,
    kDisplay = 1u << 0,    // show the current frame differently (channel)
    kCamera = 1u << 1,     // restart the progressive render at the cheap level
    kSettings = 1u << 2,   // a render setting changed: new renderers, restart
    kScreenshot = 1u << 3, // write the current view
    kClose = 1u << 4,
    kHelp = 1u << 5,
    kResetCamera = 1u << 6, // back to the scene's camera
};

struct ViewControls {
    Shown shown = Shown::Beauty;
};

// `key` and `mods` are GLFW's (GLFW_KEY_*, GLFW_MOD_SHIFT). Changes `sc` for settings keys and
// `controls` for the channel; the camera keys (R: reset) are the loop's. A setting beyond the
// scene file's limits is refused with a message in `note`.
unsigned handle_key(int key, int mods, scene::Scene& sc, ViewControls& controls, std::string& note);

// The key list of `furgather view --help` (the settings' keys from the settings table).
std::string view_keys();

// One line of the current settings, for the title bar.
std::string settings_line(const scene::Scene& sc, const ViewControls& controls);

} // namespace fg::viewer
