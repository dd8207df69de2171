#pragma once
// Radiance RGBE (.hdr, .pic) input, written from the format's description: a text header
// starting "#?RADIANCE" or "#?RGBE", optional FORMAT=32-bit_rle_rgbe (XYZE is refused), a blank
// line, the resolution line "-Y H +X W" (the only orientation supported: rows top to bottom),
// then H scanlines, each either flat (4 bytes per pixel) or new-style run-length encoded
// (2, 2, W >> 8, W & 255, then each of the 4 components as runs). Old-style RLE (repeat
// markers inside flat data, not written since the early 1990s) is not supported.
//
// A texel (m_r, m_g, m_b, e) decodes as (m + 0.5) * 2^(e - 136), and e == 0 as black: the
// centre of its quantization bin, as Radiance's own reader does. EXPOSURE= lines are ignored, as
// most renderers do; scale with the environment's intensity instead.
#include "image/image.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace fg::image {

inline constexpr uint64_t kMaxHdrPixels = 1ull << 28;

// The whole file in memory, parsed with every read bounds-checked: a pure function of the
// bytes (a fuzz target can call it). Returns channels R, G, B (SampleType::Float). Throws
// fg::InputError "<source>: byte N: <problem>" for any malformed or truncated input, and
// before allocating, when the resolution asks for more pixels than the bytes can encode.
Image parse_hdr(std::span<const std::byte> bytes, const std::string& source);

// Reads `path` and parses it; fg::InputError for a missing or unreadable file too.
Image read_hdr(const std::filesystem::path& path);

} // namespace fg::image
