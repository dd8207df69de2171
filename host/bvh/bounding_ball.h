#pragma once
// A ball around the whole skin: proof that a gather ray misses every skin triangle, without
// tracing it. Every triangle lies in the convex hull of its vertices, so inside the ball about c
// that holds them all; a ray from outside the ball whose line does not enter it ahead of its
// origin meets no triangle. Hair grown past the skin's bounds (long hair below a head, the tips
// of a furball's fur) has most of its rays leave that way: the gather asks the ball before the
// skin BVH (shaders/passes/hair_gather.glsl, skin_may_reach).
//
// The test rounds as the interior ball's does (bvh/interior_ball.h): its offsets are off by a
// few ulps of the origin's distance from c, so the radius grows by kBallRoundingUlps ulps of the
// farthest ray origin besides a relative kInteriorBallMargin, and the watertight triangle test,
// exact at edges, reports no hit past a triangle's own float box.
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <optional>

namespace fg::bvh {

// xyz = c, the centre of the vertices' box rounded to float; w = the largest vertex distance
// from c, computed in double, grown by the margins for ray origins in [origins_lo, origins_hi]
// and rounded up. None for a mesh without triangles or with a non-finite vertex.
std::optional<glm::vec4> bounding_ball(const scene::Mesh& mesh, const glm::dvec3& origins_lo,
                                       const glm::dvec3& origins_hi);

// Whether the ray origin + t w (w unit, t > 0) may meet the ball: its origin is inside it or
// its line enters it ahead. False proves a miss of everything inside. The device test's twin.
bool ray_may_reach_ball(const glm::vec4& ball, const glm::vec3& origin, const glm::vec3& w);

} // namespace fg::bvh
