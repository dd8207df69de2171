#include "image/tone_map.h"

#include <algorithm>
#include <cmath>

namespace fg::image {

double srgb_encode(double linear) {
    if (linear <= 0.0031308) return 12.92 * linear;
    return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double tone_map_to_srgb(float linear, const ToneMap& tm) {
    double x = double(linear) * std::exp2(double(tm.exposure_stops));
    if (!(x > 0.0)) return 0.0; // NaN, zero, negative
    x = tm.curve == ToneCurve::Reinhard ? x / (1.0 + x) : std::min(x, 1.0); // Inf -> 1 (Clamp)
    if (std::isnan(x)) x = 1.0;                                           // Inf / Inf (Reinhard)
    return std::clamp(srgb_encode(x), 0.0, 1.0);
}

uint8_t tone_map_to_srgb8(float linear, const ToneMap& tm) {
    return static_cast<uint8_t>(std::lround(tone_map_to_srgb(linear, tm) * 255.0));
}

} // namespace fg::image
