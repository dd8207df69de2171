#pragma once
// A ball inside a closed skin: proof that a ray meets the skin, without tracing it.
//
// A closed mesh (every edge shared by two triangles, in opposite directions) whose triangles all
// face away from a point c (c strictly inside every triangle's plane) is star-shaped about c: the
// ray from c through any point meets the surface once, no nearer than the nearest plane. So the
// ball about c with that plane distance as radius lies inside the skin. A ray whose line enters
// the ball ahead of its origin crosses the surface ahead of it (going in, or coming out), and the
// watertight triangle test (ray_triangle.h) lets no such ray through an edge: the skin's any-hit
// query would say "hit". The gather asks the ball first (shaders/lib/skin_interior.glsl).
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <optional>

namespace fg::bvh {

// Radius kept under the nearest plane's distance, relative: room for the float rounding of the
// ray test on the device (a few ulps of the squared distances).
inline constexpr double kInteriorBallMargin = 1e-4;

// c = the mean of the triangles' vertices; xyz = c, w = the radius (shrunk by the margin). None
// when the mesh is open, not consistently wound, degenerate, or not star-shaped about c.
std::optional<glm::vec4> interior_ball(const scene::Mesh& mesh);

// Whether the ray origin + t w (w unit, t > 0) meets the ball's interior: the device test's twin.
bool ray_meets_ball(const glm::vec4& ball, const glm::vec3& origin, const glm::vec3& w);

} // namespace fg::bvh
