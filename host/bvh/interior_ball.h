#pragma once
// A ball inside a closed skin: proof that a ray meets the skin, without tracing it.
//
// Let a closed mesh (every edge shared by two triangles, in opposite directions) have all its
// triangles face away from a point c (c strictly inside every triangle's plane). Seen from c
// every triangle then subtends a positive solid angle, so c's winding number is at least 1, and
// so is that of every point nearer c than the nearest plane: the ball about c with that plane
// distance as radius lies inside the skin. A ray whose line enters the ball ahead of its origin
// passes a point of winding number >= 1 and goes on to infinity (winding number 0): it crosses
// the surface ahead of it, and the watertight triangle test (ray_triangle.h) lets no such ray
// through an edge, so the skin's any-hit query would say "hit". The gather asks the ball first
// (shaders/lib/skin_balls.glsl).
//
// The ray test rounds: its perpendicular offset d - (d.w) w is off by a few ulps of |d|, the
// distance from the centre to the ray's origin, and only to second order in |w| - 1. So the
// radius gives up kBallRoundingUlps ulps of the largest such distance (the corner of the box
// holding every ray origin farthest from c) besides a relative kInteriorBallMargin.
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>

namespace fg::bvh {

inline constexpr double kInteriorBallMargin = 1e-4;
inline constexpr double kBallRoundingUlps = 16.0;

// One closed part of a mesh (merged skins): triangles [first, first + count).
struct MeshPart {
    uint32_t first = 0;
    uint32_t count = 0;
};

// c = the mean of the part's triangle vertices, rounded to float; xyz = c, w = the radius,
// computed in double from the float vertices and rounded down, for rays starting anywhere in
// [origins_lo, origins_hi]. None when the part is open, not consistently wound, degenerate, not
// star-shaped about c, or when the margins leave no radius.
std::optional<glm::vec4> interior_ball(const scene::Mesh& mesh, MeshPart part, const glm::dvec3& origins_lo,
                                       const glm::dvec3& origins_hi);

// The largest distance from c to a corner of the box [lo, hi]: the farthest ray origin there,
// whose ulps the balls' margins cover.
double farthest_corner(const glm::dvec3& c, const glm::dvec3& lo, const glm::dvec3& hi);

// Whether the ray origin + t w (w unit, t > 0) meets the ball's interior: the device test's twin.
bool ray_meets_ball(const glm::vec4& ball, const glm::vec3& origin, const glm::vec3& w);

} // namespace fg::bvh
