#pragma once
// A cheap proof that the skin fit (prep/skin_fit.h) lifts no point of a strand whose root is on
// its skin (as authored or after the fit's move), so the fit can skip the closest-point query of
// every later point (the furball's 572k of them cost 0.8 s of its 1.1 s load).
//
// The fit lifts point p when, q being its closest skin point, n the skin's direction there and
// p - q longer than the on-skin tolerance (32 float ulps), angle(p - q, n) > 120 degrees.
// Lemma: let q lie on a triangle T whose shading normals (every vertex normal, so every normal
// interpolated on T) are within a tilt a of a normal n_T of T's plane, let p be at a height
// h >= 0 above that plane on n_T's side, and |p - q| <= r. Then angle(p - q, n_T) <= acos(h / r)
// and angle(p - q, n) <= acos(h / r) + a: not lifted while that is under 120 degrees. The
// float rounding of q (assumed under kRoundingUlps ulps of the largest coordinate of p and T)
// is covered by using the lemma only for points at least kHeightUlps ulps above the plane, with
// r grown by the rounding and a limit of kAngleLimit: then a lift would need a rounding of
// over 20 ulps.
//
// The closest triangle of p is not known without the query, but any triangle bounds its distance:
// the query returns no triangle farther from p than the root's triangle is (the root is on it),
// up to float rounding (a 2^-9 relative margin); that bound is r. So one traversal of the skin
// BVH per strand visits every box within r of some point, and each triangle in them must pass
// the lemma for every such point, or be farther from it than r (its distance computed as the
// query computes it). A triangle that does neither fails the proof: the strand takes the exact
// path. The proof never skips a point that the fit would lift; it may fail for strands that the
// fit leaves alone (near a crease, beside triangles whose normals are tilted far).
#include "bvh/bvh.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace fg::scene {

inline constexpr double kAngleLimit = 110.0, kMaxTilt = 75.0; // degrees

// The largest coordinate's magnitude: what a float's ulps are relative to.
inline double max_abs(const glm::dvec3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }
inline constexpr float kHeightUlps = 256.0f, kRoundingUlps = 16.0f;

// Per triangle, for the lemma: n_T (unit; the side of the shading normals), its plane's offset
// dot(n_T, vertex 0), the least h / r at which the lemma holds (cos(kAngleLimit - a), 0 for
// a tilt up to 20 degrees; more than 1: never, for zero area, a normal too short or tilted over
// kMaxTilt), and the least height (the triangle's kHeightUlps ulps).
struct SkinPlane {
    glm::dvec3 normal{0.0};
    double offset = 0;
    double least_ratio = 2;
    double min_height = 0;
};

// The lemma for all the triangles under one node of the skin BVH at once: their normals lie
// within the angle `spread` of `axis`, their least ratio and least height are at most these, and
// their planes pass at most `reach` below `centre` (the node box's; reach = the largest
// offset_T - n_T . centre). Then p lies at a height h = n_T . d + (n_T . centre - offset_T)
// >= |d| cos(min(angle(d, axis) + spread, pi)) - reach above each plane (d = p - centre), so a point
// whose bound passes their tests passes each triangle's: it leaves the traversal there.
// usable: every plane defined and the spread under 90 degrees.
struct NodeCone {
    glm::dvec3 axis{0.0}, centre{0.0};
    double reach = 0;
    double cos_spread = 0, sin_spread = 1;
    double least_ratio = 2, min_height = 0;
    bool usable = false;
};

struct SkinPlanes {
    std::vector<SkinPlane> planes; // one per triangle
    std::vector<NodeCone> nodes;   // one per node of cones_of (none: no node tests)
    const bvh::Bvh* cones_of = nullptr; // the BVH the cones were built for: used only with it
};

// The planes of skin's triangles and the cones of skin_bvh's nodes (its BVH).
SkinPlanes skin_planes(const Mesh& skin, const bvh::Bvh& skin_bvh);

// True when the fit would lift no point of `points` after the first (float values, as the fit
// queries them); `near_triangle` is any skin triangle near the strand (its root's closest, for
// tight bounds). False decides nothing: run the fit.
bool strand_clears_skin(std::span<const glm::dvec3> points, uint32_t near_triangle, const Mesh& skin,
                        const bvh::Bvh& skin_bvh, const SkinPlanes& planes);

} // namespace fg::scene
