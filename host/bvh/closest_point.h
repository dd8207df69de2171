#pragma once
// The point of the skin closest to a point in space (each strand root's occlusion normal comes
// from it): branch and bound over the triangle BVH, nearer child first, pruning every box that
// is farther than the best triangle so far.
#include "bvh/bvh.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace fg::bvh {

struct SurfacePoint {
    uint32_t triangle = 0xffffffffu; // kNoHit for an empty mesh
    glm::vec3 position{0.0f};
    glm::vec3 barycentric{0.0f};     // weights of the triangle's three vertices
    float distance = 0.0f;           // |position - p|; +inf for an empty mesh
};

SurfacePoint closest_point(const Bvh& bvh, const scene::Mesh& mesh, glm::vec3 p);

// The closest point's squared distance to p on one triangle, as closest_point computes it (the
// same bits: prep/skin_clearance.h relies on that); q and its barycentric weights beside it.
float squared_distance_to_triangle(const scene::Mesh& mesh, uint32_t triangle, const glm::vec3& p, glm::vec3& q,
                                   glm::vec3& barycentric);

} // namespace fg::bvh
