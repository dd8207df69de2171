#pragma once
// The scene file: versioned JSON ("furgather_scene": 1), every field documented with its unit
// and default in docs/scene-format.md. Unknown fields, wrong types and out-of-range values are
// InputErrors naming the file and the JSON path.
#include "scene/scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace fg::scene {

// Parses and checks the description only: no file is opened (paths are resolved against
// `base_dir` but not read). The fuzz target calls this.
Scene parse_scene_description(std::string_view json, const std::filesystem::path& base_dir,
                              const std::string& source_name);

// parse_scene_description, then load_scene_assets (meshes, grooms, checks on referenced files).
Scene parse_scene(std::string_view json, const std::filesystem::path& base_dir,
                  const std::string& source_name);

// Reads `path` and parses it with its folder as the base for relative paths.
Scene load_scene(const std::filesystem::path& path);

// The same without loading the assets: for callers that change the scene (command-line
// overrides) before calling load_scene_assets themselves.
Scene load_scene_description(const std::filesystem::path& path);

} // namespace fg::scene
