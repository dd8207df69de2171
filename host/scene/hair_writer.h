#pragma once
// Writes Cem Yuksel's .hair grooms (layout in scene/hair_format.h): the segments array only when
// strands differ in point count, the thickness array (2 x radius) only when radii differ.
#include "scene/groom.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace fg::scene {

// Throws InputError when the groom cannot be represented (a strand of more than 65,536 points).
// `info` is cut to the header's 88 bytes.
std::vector<std::byte> serialize_hair(const Groom& groom, const std::string& info = "furgather");

void write_hair(const std::filesystem::path& path, const Groom& groom,
                const std::string& info = "furgather");

} // namespace fg::scene
