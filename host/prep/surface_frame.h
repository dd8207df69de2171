#pragma once
// Directions at a strand's root, shared by strand preparation and child generation: the skin's
// normal at its closest point, and a perpendicular to any direction.
#include "bvh/closest_point.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <cmath>

namespace fg::scene {

// The axis least aligned with unit t, made perpendicular: deterministic and never degenerate.
inline glm::dvec3 any_perpendicular(const glm::dvec3& t) {
    const glm::dvec3 a = std::fabs(t.x) <= std::fabs(t.y) && std::fabs(t.x) <= std::fabs(t.z)
                             ? glm::dvec3(1, 0, 0)
                         : std::fabs(t.y) <= std::fabs(t.z) ? glm::dvec3(0, 1, 0)
                                                            : glm::dvec3(0, 0, 1);
    return glm::normalize(a - glm::dot(a, t) * t);
}

// The skin's outward direction at `sp`, not normalized: the vertex normals interpolated where
// the mesh has them (and they do not cancel), else the triangle's geometric normal.
inline glm::dvec3 skin_direction_at(const Mesh& skin, const bvh::SurfacePoint& sp) {
    const glm::uvec3 t = skin.triangles[sp.triangle];
    const glm::dvec3 p0 = skin.positions[t.x], p1 = skin.positions[t.y], p2 = skin.positions[t.z];
    glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
    if (skin.normals.size() == skin.positions.size()) {
        const glm::dvec3 b = sp.barycentric;
        const glm::dvec3 interp = b.x * glm::dvec3(skin.normals[t.x]) + b.y * glm::dvec3(skin.normals[t.y]) +
                                  b.z * glm::dvec3(skin.normals[t.z]);
        if (glm::dot(interp, interp) > 1e-12) n = interp;
    }
    return n;
}

} // namespace fg::scene
