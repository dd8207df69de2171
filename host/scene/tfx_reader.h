#pragma once
// AMD TressFX .tfx grooms, versions 3 and 4 (layouts: ../shared/data/README.md):
// - v4: 160-byte header; f32 version, u32 strands, u32 vertices per strand, then byte offsets of
//   positions (4 floats per vertex), strand UVs, vertex UVs, strand thickness, colours.
// - v3: 296-byte header; the same first three words, the positions' offset in word 36 (3 floats
//   per vertex) and the per-strand thickness offset in word 37.
// Every strand has the same vertex count. The optional per-strand thickness is a scale factor,
// returned in Groom::radii (every point of a strand gets its strand's factor; 1 when absent):
// the scene multiplies it by its radius.
#include "scene/groom.h"
#include "scene/groom_builder.h"

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace fg::scene {

// Pure function of the bytes (the fuzz target calls it). Throws InputError naming
// `source_name`, the byte offset and the problem.
Groom parse_tfx(std::span<const std::byte> bytes, const std::string& source_name,
                StrandDrops* drops = nullptr);

Groom load_tfx(const std::filesystem::path& path, StrandDrops* drops = nullptr);

} // namespace fg::scene
