#pragma once
// Strands put on their skin (docs/scene-format.md, grooms' `fit_to_skin`): groom files are
// authored against a mesh that is not always the one they ship with (the TressFX bear's roots lie
// up to 4.7 units off its body, on both sides, in smooth patches a pose apart), and a strand
// point under the skin has every skin ray blocked: black in every mode with skin occlusion.
// - a root farther than on_skin_tolerance from the skin moves to its closest skin point, the
//   strand translated with it (its shape kept);
// - then every later point that lies under the skin (against the skin's normal at its closest
//   point, by more than the tolerance) is lifted to rest on it: its axis one radius above that
//   closest point, along the normal there (a point exactly on the surface would leave its rays
//   from the surface, where any tilt of N_O against the local normal sends them into the skin).
// A strand on the skin above it is returned unchanged to the bit.
#include "bvh/closest_point.h"
#include "prep/skin_clearance.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace fg::bvh {
struct Bvh;
}

namespace fg::scene {

struct SkinFit {
    bool moved = false;         // the root was off the skin: the strand was translated
    bool cleared = false;       // on the skin (after the move), proved clear of it: no
                                // per-point query ran (prep/skin_clearance.h)
    std::size_t lifted = 0;     // points under the skin lifted onto it (after the translation)
};

// Distances at or under this count as zero: the float rounding of a point on the surface and of
// its closest point, 32 float ulps of the largest coordinate of p and of the closest triangle.
double on_skin_tolerance(const glm::dvec3& p, const Mesh& skin, const bvh::SurfacePoint& sp);

// `root_on_skin`: the closest skin point of points[0] (the caller has it already); `radii` one
// per point. With `planes` (skin_planes(skin, skin_bvh)), a strand that strand_clears_skin() proves clear
// once its root is on the skin skips the per-point queries (prep/skin_clearance.h).
SkinFit fit_strand_to_skin(std::vector<glm::dvec3>& points, std::span<const float> radii,
                           const bvh::SurfacePoint& root_on_skin, const Mesh& skin,
                           const bvh::Bvh& skin_bvh, const SkinPlanes* planes = nullptr);

} // namespace fg::scene
