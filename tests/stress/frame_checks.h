#pragma once
// What every rendered frame must satisfy whatever the scene (issue 6): every channel finite
// (depth may be +inf, for "nothing hit"), radiance inside its physical range, coverage a
// fraction of the samples, ids valid, and the device counters consistent with the pixels.
#include "render/renderer.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fg::test::stress {

// The frame's physical range. Every estimator of the renderer is a convex combination of
// environment lookups times an albedo (hair: the self-normalized lobe estimators times Kd and
// Ks; skin: a cosine-weighted mean times its albedo; background: the environment itself), so
// per channel c, with L = the environment's largest radiance:
//   beauty_c   <= L_c ((1 - coverage) + hair (Kd_c + Ks_c) + skin albedo_c)
//   diffuse_c  <= L_c (hair Kd_c + skin albedo_c),  specular_c <= L_c hair Ks_c
// hair and skin being the pixel's fractions of samples on each, and every value >= 0.
struct FrameBounds {
    glm::vec3 environment_max{0.0f};
    glm::vec3 kd{0.0f}, ks{0.0f}, skin_albedo{0.0f};
    uint32_t strands = 0;
    uint32_t spp = 1;
};

// Relative slack on the upper bounds: float sums of up to 1024 rays and the cache's
// four-tap blend round a few ulps; 1e-4 is far above that and far below any real excess.
inline constexpr double kRadianceSlack = 1e-4;

// Problems found, each naming the pixel, channel and value; at most `limit` of them.
std::vector<std::string> check_frame(const render::Frame& frame, const FrameBounds& bounds,
                                     std::size_t limit = 8);

} // namespace fg::test::stress
