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
// Hair after strand preparation (guides and children): the list of segments drawn in pieces
// holds 8 bytes per hair point in one storage buffer, and lavapipe's maxStorageBufferRange is
// 128 MiB, so 2^24 points; the per-point texel buffers (maxTexelBufferElements 2^27) and
// 2^32-bit offsets bind later. The strand count is held to the same bound. A scene over either
// is refused at load, before children are generated or anything is allocated.
inline constexpr uint64_t kMaxHairPoints = uint64_t(1) << 24;
inline constexpr uint64_t kMaxHairStrands = uint64_t(1) << 24;
// Device bytes per prepared hair point and per strand (render/hair_upload.cpp: points, frames,
// tangents 16 B each, point strand 4 B, the pieces list 8 B; strands and strand normals 16 B
// each), for the estimate in the refusal message and `furgather inspect`.
inline constexpr uint64_t kHairDeviceBytesPerPoint = 16 * 3 + 4 + 8;
inline constexpr uint64_t kHairDeviceBytesPerStrand = 32;
// The shading cache's pool (render/cache_plan.h) gives every strand in the frame at least
// 2^(floor(log2 min_points) + 1) + 1 entries per lobe, 16 bytes each, in one storage buffer:
// with every strand in the frame, that bound must fit lavapipe's 128 MiB as well.
inline constexpr uint64_t kMaxStorageBufferBytes = uint64_t(128) << 20;
inline constexpr uint64_t kCacheEntryBytes = 16;

} // namespace fg::scene
