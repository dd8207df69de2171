#pragma once
// Rays and the conservative ray/box slab test shared by every host traversal. The GLSL twin is
// shaders/lib/ray.glsl; both compute the same floats in the same order.
#include "bvh/aabb.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace fg::bvh {

constexpr uint32_t kNoHit = 0xffffffffu;

// A ray hits at t in (0, tmax): t is in units of |dir|, which need not be 1.
struct Ray {
    glm::vec3 origin;
    glm::vec3 dir;
    float tmax = std::numeric_limits<float>::infinity();
};

// 1/dir with zero components replaced by a huge finite slope, so (plane - origin) * inverse is
// never 0 * inf = NaN: a ray in a slab's plane then counts as inside that slab (conservative).
inline glm::vec3 safe_inverse(const glm::vec3& d) {
    glm::vec3 r;
    for (int i = 0; i < 3; ++i)
        r[i] = 1.0f / (std::abs(d[i]) < 1e-30f ? std::copysign(1e-30f, d[i]) : d[i]);
    return r;
}

// 1 + 2 gamma(3) (Ize 2013, "Robust BVH ray traversal"): scaling the far distance by it makes
// the float slab test never miss a box that the exact ray touches.
constexpr float kSlabFarScale = 1.0000003576f;

// For the line origin + t w (w unit) and a centre c, d = origin - c: the offset from c of the
// line's nearest point to it, which lies `along` ahead of the origin (GLSL twin: line_offset).
inline glm::vec3 line_offset(const glm::vec3& d, const glm::vec3& w, float& along) {
    along = -glm::dot(d, w);
    return d + along * w;
}

// Entry distance into the box clipped to [0, tmax], or +inf when the ray misses it.
inline float ray_box_entry(const glm::vec3& origin, const glm::vec3& inverse, float tmax,
                           const glm::vec3& lo, const glm::vec3& hi) {
    const glm::vec3 t0 = (lo - origin) * inverse;
    const glm::vec3 t1 = (hi - origin) * inverse;
    const glm::vec3 tn = glm::min(t0, t1), tf = glm::max(t0, t1);
    const float entry = std::max(std::max(tn.x, tn.y), std::max(tn.z, 0.0f));
    const float exit = std::min(std::min(tf.x, tf.y), tf.z) * kSlabFarScale;
    return entry <= std::min(exit, tmax) ? entry : std::numeric_limits<float>::infinity();
}

} // namespace fg::bvh
