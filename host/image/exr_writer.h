#pragma once
// OpenEXR output: every channel of an Image at its own SampleType, ZIP compression, scanline
// order top to bottom, written through an AtomicFile (never a half-written image).
#include "image/exr_attributes.h"
#include "image/image.h"

#include <cstddef>
#include <filesystem>

namespace fg::image {

// What the writer had to change so that the file holds only finite, representable values.
struct ExrWriteStats {
    std::size_t clamped = 0;      // half samples beyond +-65504 (Inf included), written as +-65504
    std::size_t nan_replaced = 0; // NaN samples (any float type), written as 0
};

// Writes `image` to `path`. Float channels keep +-Inf (Z uses +inf for "no hit"); half
// channels clamp to the half range instead of overflowing to Inf. Throws fg::InputError naming
// the path when it cannot be written (see check_writable) and std::invalid_argument for a
// malformed Image (empty, planes of the wrong size) or a reserved attribute name.
ExrWriteStats write_exr(const std::filesystem::path& path, const Image& image,
                        const ExrAttributes& attributes = {});

} // namespace fg::image
