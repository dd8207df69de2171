#pragma once
// The built-in furball, so `furgather render` works with no scene file: scenes/furball.json,
// embedded as text at build time (host/CMakeLists.txt) and parsed like any scene file.
#include "scene/scene.h"

#include <string_view>

namespace fg::scene {

std::string_view default_scene_json(); // the text of scenes/furball.json
Scene default_scene();                 // parsed, assets loaded (52,000 strands grown)

} // namespace fg::scene
