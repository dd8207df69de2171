#pragma once
// Bounds on the render settings, shared by the scene file and the command-line overrides so
// both reject the same values.
#include "scene/json_fields.h"

#include <cstdint>

namespace fg::scene {

// Samples per pixel: a square (a sqrt(spp) x sqrt(spp) grid of jittered strata), at most 16^2.
inline constexpr int64_t kMaxSpp = 256;
inline constexpr bool is_valid_spp(int64_t spp) {
    int64_t r = 0;
    while (r * r < spp) ++r;
    return spp >= 1 && spp <= kMaxSpp && r * r == spp;
}
inline constexpr const char* kSppRule = "must be a square number (1, 4, 9, 16, ..., 256)";
inline constexpr int64_t kMaxGatherRays = 4096;
inline constexpr int64_t kMaxCachePoints = 4096;
inline constexpr int64_t kMaxResolution = 16384;
// Pixels of screen length per cache point: above 0, at most a large image's diagonal.
inline constexpr Range kDensityRange{0, 1e5, true, false};

} // namespace fg::scene
