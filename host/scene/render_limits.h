#pragma once
// Bounds on the render settings, shared by the scene file and the command-line overrides so
// both reject the same values.
#include "scene/json_fields.h"

#include <cstdint>

namespace fg::scene {

inline constexpr int64_t kMaxSpp = 65536;
inline constexpr int64_t kMaxGatherRays = 4096;
inline constexpr int64_t kMaxCachePoints = 4096;
inline constexpr int64_t kMaxResolution = 16384;
// Pixels of screen length per cache point: above 0, at most a large image's diagonal.
inline constexpr Range kDensityRange{0, 1e5, true, false};

} // namespace fg::scene
