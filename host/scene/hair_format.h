#pragma once
// Cem Yuksel's .hair format (cemyuksel.com/research/hairmodels), written from its public spec:
// a 128-byte little-endian header, then the arrays its bit flags name, in this order.
//   0  char[4]  "HAIR"
//   4  u32      strand count
//   8  u32      total point count
//  12  u32      flags: bit 0 segments array, 1 points array (required), 2 thickness array,
//               3 transparency array, 4 colour array; bits 5-31 reserved (must be 0)
//  16  u32      default segments per strand (used when there is no segments array)
//  20  f32      default thickness
//  24  f32      default transparency
//  28  f32[3]   default colour
//  40  char[88] file information (ASCII)
// Arrays: segments u16[strands], points f32[3][points], thickness f32[points],
// transparency f32[points], colour f32[3][points]. A strand of n segments has n + 1 points.
// furgather reads thickness as the strand's diameter (radius = thickness / 2), and ignores
// transparency and colour after checking their sizes.
#include <cstddef>
#include <cstdint>

namespace fg::scene::hair_format {

inline constexpr char kSignature[4] = {'H', 'A', 'I', 'R'};
inline constexpr std::size_t kHeaderBytes = 128;
inline constexpr std::size_t kInfoBytes = 88;

inline constexpr uint32_t kHasSegments = 1u << 0;
inline constexpr uint32_t kHasPoints = 1u << 1;
inline constexpr uint32_t kHasThickness = 1u << 2;
inline constexpr uint32_t kHasTransparency = 1u << 3;
inline constexpr uint32_t kHasColor = 1u << 4;
inline constexpr uint32_t kKnownFlags =
    kHasSegments | kHasPoints | kHasThickness | kHasTransparency | kHasColor;

inline constexpr std::size_t kStrandCountAt = 4;
inline constexpr std::size_t kPointCountAt = 8;
inline constexpr std::size_t kFlagsAt = 12;
inline constexpr std::size_t kDefaultSegmentsAt = 16;
inline constexpr std::size_t kDefaultThicknessAt = 20;
inline constexpr std::size_t kDefaultTransparencyAt = 24;
inline constexpr std::size_t kDefaultColorAt = 28;
inline constexpr std::size_t kInfoAt = 40;

} // namespace fg::scene::hair_format
