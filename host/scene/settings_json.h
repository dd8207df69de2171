#pragma once
// The scene file's settings sections (hair_material, skin_material, occlusion, environment,
// render) read by the settings table (settings_schema.h): each field with its descriptor's type,
// range and rules, unknown fields refused with the nearest known name.
#include "scene/json_fields.h"
#include "scene/scene.h"

#include <filesystem>
#include <string_view>

namespace fg::scene {

// The sections the table reads, in the scene file's order.
inline constexpr std::string_view kSettingsSections[] = {"hair_material", "skin_material",
                                                         "occlusion", "environment", "render"};

// Reads the object `v` of section `section` into `sc` (fields left out keep their values);
// `base` resolves relative paths. Throws InputError naming the file and the JSON path.
void read_settings_section(const JsonValue& v, std::string_view section, Scene& sc,
                           const std::filesystem::path& base);

} // namespace fg::scene
