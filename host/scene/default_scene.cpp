#include "scene/default_scene.h"

#include "scene/scene_json.h"

namespace fg::scene {

extern const char kFurballJson[]; // generated from scenes/furball.json (furball_json.cpp.in)

std::string_view default_scene_json() { return kFurballJson; }

Scene default_scene() {
    // The furball references no files, so the base folder is never used.
    return parse_scene(default_scene_json(), std::filesystem::path("."), "built-in furball");
}

} // namespace fg::scene
