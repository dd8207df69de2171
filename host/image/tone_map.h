#pragma once
// Scene-linear radiance to display sRGB for previews. Exposure scales by 2^stops; the curve
// then maps [0, inf) into [0, 1]:
//   Clamp     min(x, 1): exact below 1, so a preview matches an EXR viewer at the same
//             exposure wherever nothing is over-exposed (the default)
//   Reinhard  x / (1 + x) per channel: keeps highlight detail, darkens mid-tones (0.5 -> 1/3)
// and the sRGB transfer function encodes the result. NaN and negative values become 0.
#include <cstdint>

namespace fg::image {

enum class ToneCurve { Clamp, Reinhard };

struct ToneMap {
    float exposure_stops = 0.0f;
    ToneCurve curve = ToneCurve::Clamp;
};

// Linear [0, 1] -> sRGB-encoded [0, 1] (IEC 61966-2-1 piecewise curve).
double srgb_encode(double linear);

// One channel through `tm` and the sRGB curve, in [0, 1] (unrounded; FLIP compares these).
double tone_map_to_srgb(float linear, const ToneMap& tm);

// One channel to an 8-bit sRGB code value: tone_map_to_srgb rounded to nearest.
uint8_t tone_map_to_srgb8(float linear, const ToneMap& tm);

} // namespace fg::image
