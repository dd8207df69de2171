#pragma once
// Reads Cem Yuksel's .hair grooms (layout in scene/hair_format.h).
#include "scene/groom.h"
#include "scene/groom_builder.h"

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace fg::scene {

// Pure function of the bytes (the fuzz target calls it). Throws InputError naming
// `source_name`, the byte offset and the problem. Radii are thickness / 2.
Groom parse_hair(std::span<const std::byte> bytes, const std::string& source_name,
                 StrandDrops* drops = nullptr);

Groom load_hair(const std::filesystem::path& path, StrandDrops* drops = nullptr);

} // namespace fg::scene
