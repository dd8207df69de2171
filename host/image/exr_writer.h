#pragma once
// OpenEXR output: every channel of an Image at its own SampleType, ZIP compression, scanline
// order top to bottom, written through an AtomicFile (never a half-written image).
#include "image/exr_attributes.h"
#include "image/image.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace fg::image {

// What the writer had to change so that the file holds only finite, representable values.
struct ExrWriteStats {
    std::size_t clamped = 0;      // half samples beyond +-65504 (Inf included), written as +-65504
    std::size_t nan_replaced = 0; // NaN samples (any float type), written as 0
    struct ChannelCount {
        std::string channel;
        std::size_t clamped = 0, nan_replaced = 0;
    };
    std::vector<ChannelCount> channels; // those with anything clamped or replaced, file order
};

// One line per channel that had samples changed, naming the file and the channel:
// "warning: out.exr: channel R: 3 samples beyond the half-float range (+-65504) were clamped".
std::vector<std::string> exr_write_warnings(const std::filesystem::path& path,
                                            const ExrWriteStats& stats);

// Writes `image` to `path`. Float channels keep +-Inf (Z uses +inf for "no hit"); half
// channels clamp to the half range instead of overflowing to Inf. Throws fg::InputError naming
// the path when it cannot be written (see check_writable) and std::invalid_argument for a
// malformed Image (empty, planes of the wrong size) or a reserved attribute name.
ExrWriteStats write_exr(const std::filesystem::path& path, const Image& image,
                        const ExrAttributes& attributes = {});

} // namespace fg::image
