#pragma once
// OpenEXR input: every channel of a scanline or tiled file (of a multi-part file, its first
// part) into an Image. Half and float channels arrive as floats (Channel::type keeps the
// file's type), uint channels as ids. The data window becomes the image; its origin is dropped.
#include "image/exr_attributes.h"
#include "image/image.h"

#include <cstdint>
#include <filesystem>

namespace fg::image {

// Limits that keep a malformed header from asking for absurd memory: a side of at most
// kMaxExrSide pixels, and decoded samples (4 bytes each) at most kMaxExrExpansion times the
// file's size (above any compression OpenEXR offers on real images) plus kExrExpansionSlack.
inline constexpr int kMaxExrSide = 32768;
inline constexpr uint64_t kMaxExrExpansion = 2048;
inline constexpr uint64_t kExrExpansionSlack = 64ull << 20;

// Throws fg::InputError naming the file and the problem: missing, not an OpenEXR file, deep
// data, subsampled channels, too large, truncated or corrupt. String, float, int and double
// (as float) attributes go to `attributes` when it is given.
Image read_exr(const std::filesystem::path& path, ExrAttributes* attributes = nullptr);

} // namespace fg::image
