#pragma once
// Ray/round-cone intersection: the hair primitive (segment_bvh.h says why). The round cone from
// (p0, r0) to (p1, r1) is the convex hull of the two end spheres: the cone tangent to both, and
// each sphere's cap beyond the tangent circle. Its surface is found as the nearest valid root of
// three quadratics (lateral cone, both caps), each checked against the part it owns.
//
// Precision: the ray origin is first moved along the ray to the closest approach of the
// segment's midpoint, and distances to the axis are taken from perpendicular vectors rather
// than differences of squares, so strands a few ulps thick relative to the distance to the
// camera still hit reliably. The GLSL twin is shaders/lib/ray_round_cone.glsl (same floats,
// same order).
#include <glm/glm.hpp>

namespace fg::bvh {

// Nearest hit at t in (0, tmax) (t in units of |dir|): true with t and the segment parameter s
// in [0, 1] of the sphere that generates the hit point (0 on the p0 cap, 1 on the p1 cap).
// Only entries count: a ray whose origin lies inside the round cone does not hit it. Thick
// strands interpenetrate near their roots (the bear's guides, of radius 0.3 there, are rooted
// closer than that), so a shading point on one strand's axis can lie inside a neighbour; were
// the neighbour's wall an occluder from inside, every ray from there would be blocked and the
// strand render black. A point inside hair sees out through it, as through its own strand.
// Instantiated for float (what the traversals use) and double (tests' reference for deciding
// which rays are numerically ambiguous).
template <class T>
bool intersect_round_cone(const glm::vec<3, T>& origin, const glm::vec<3, T>& dir, T tmax,
                          const glm::vec<4, T>& p0r0, const glm::vec<4, T>& p1r1, T& t, T& s);
// Whether `point` lies strictly inside the round cone (on the surface: outside).
template <class T>
bool round_cone_contains(const glm::vec<3, T>& point, const glm::vec<4, T>& p0r0, const glm::vec<4, T>& p1r1);
extern template bool round_cone_contains<float>(const glm::vec3&, const glm::vec4&, const glm::vec4&);
extern template bool round_cone_contains<double>(const glm::dvec3&, const glm::dvec4&, const glm::dvec4&);

extern template bool intersect_round_cone<float>(const glm::vec3&, const glm::vec3&, float, const glm::vec4&,
                                                 const glm::vec4&, float&, float&);
extern template bool intersect_round_cone<double>(const glm::dvec3&, const glm::dvec3&, double,
                                                  const glm::dvec4&, const glm::dvec4&, double&, double&);

} // namespace fg::bvh
