#pragma once
// The point of a triangle closest to p, by the Voronoi regions of its vertices, edges and face
// (Ericson, Real-Time Collision Detection, 5.1.5): no square roots, no divisions but one.
#include <glm/glm.hpp>

namespace fg::bvh {

// Returns the closest point; `barycentric` gets its weights of (a, b, c).
glm::vec3 closest_point_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                    const glm::vec3& c, glm::vec3& barycentric);

} // namespace fg::bvh
