#pragma once
// Watertight ray/triangle intersection (Woop, Benthin, Wald 2013, "Watertight ray/triangle
// intersection", JCGT 2(1)): the triangle is sheared into the ray's space with the ray along +z,
// where the 2D edge functions of a shared edge are computed from the same numbers on both sides,
// so no ray slips between two triangles. Two-sided. The GLSL twin is
// shaders/lib/ray_triangle.glsl and computes the same floats in the same order (without FMA
// contraction), so the two agree except where an edge function rounds to a different sign.
// The paper's double-precision fallback for edge functions of exactly 0 is left out: a zero
// still counts as inside, so shared edges stay closed; only the tie is not broken exactly.
#include "bvh/ray.h"

namespace fg::bvh {

struct WatertightRay {
    glm::vec3 origin;
    int kx, ky, kz;      // permutation: kz the dominant axis of dir
    float sx, sy, sz;    // shear constants
};

WatertightRay watertight_setup(const glm::vec3& origin, const glm::vec3& dir);

// Hit at t in (0, tmax): true with t and the barycentric weights of v1 and v2.
bool intersect_triangle(const WatertightRay& r, float tmax, const glm::vec3& v0, const glm::vec3& v1,
                        const glm::vec3& v2, float& t, glm::vec2& barycentric);

} // namespace fg::bvh
