#pragma once
// Pictures of a difference, for a person looking at a failed comparison: a heat map of a
// per-pixel error in [0, 1] (black, purple, orange, pale yellow: a five-stop approximation of
// matplotlib's "magma", the map the FLIP paper shows its errors in) and a side-by-side strip
// of the image, the reference and the heat map.
#include "image/flip.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace fg::image {

// An error in [0, 1] (clamped; NaN as 1) to an 8-bit sRGB colour.
std::array<uint8_t, 3> heat_color(float error);

// Writes the heat map of `error` (width * height values) as a PNG.
void write_heat_map(const std::filesystem::path& path, int width, int height,
                    const std::vector<float>& error);

// Writes image | reference | heat map, separated by 2-pixel grey bars, as one PNG.
void write_side_by_side(const std::filesystem::path& path, const SrgbImage& image,
                        const SrgbImage& reference, const std::vector<float>& error);

} // namespace fg::image
