#pragma once
// The PNG preview of a render: 8-bit sRGB from the beauty's R, G, B through a ToneMap, written
// through an AtomicFile. By default the colour is written as is with no alpha, which for
// premultiplied colour is exactly "over black"; keep_alpha writes RGBA with the colour
// un-premultiplied (divided by A where A > 0), as PNG's straight alpha requires.
#include "image/image.h"
#include "image/tone_map.h"

#include <filesystem>
#include <cstdint>
#include <string>
#include <vector>

namespace fg::image {

struct PngOptions {
    ToneMap tone;
    bool keep_alpha = false;
    std::string layer; // "" for R, G, B (and A); "diffuse" for diffuse.R, diffuse.G, ...
};

// Throws fg::InputError naming the path when it cannot be written, std::out_of_range (from
// Image::values) when the image lacks the layer's R, G, B or the A that keep_alpha needs.
void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options = {});

// 8-bit sRGB pixels written as they are (r, g, b interleaved, row-major): heat maps and
// composites that are already display values. std::invalid_argument when the size is wrong.
void write_png_rgb8(const std::filesystem::path& path, int width, int height,
                    const std::vector<uint8_t>& rgb);

} // namespace fg::image
