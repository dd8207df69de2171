#pragma once
// Child strands generated from a groom's guide strands at scene load (render time only: the
// guides on disk are unchanged). Two modes, after the tools the assets come from:
// - simple (TressFX follow hairs, Blender "simple" children): a child follows its own guide at a
//   root offset drawn in a disk of `radius` on the skin's tangent plane at the guide's root; the
//   offset is carried along the guide by its rotation-minimizing frame (so it stays in the plane
//   perpendicular to the guide, as TressFX's offset perpendicular to the first segment) and grows
//   toward the tip by (1 + tip_spread * s);
// - interpolated (Blender "interpolated", Houdini guide interpolation): the root is drawn the same
//   way, then the child's shape is a weighted blend of the shapes (points minus root) of the
//   `guides` guides whose roots are nearest its root, so children fill the gaps between guides.
// Both then pull toward their own guide by clump(s) = clump * s^clump_shape (0 at the root), vary
// their length (a child follows the guide's curve to the fraction 1 - length_variation * u) and
// thickness, and put the root on the skin (its closest point; the child moves with it).
// The guides' few points are first made smooth by the centripetal Catmull-Rom spline
// (catmull_rom.h); children sample that curve at `points` points (default: the guide's point
// count, at least kDefaultChildPoints).
// Child k of guide g has index g * count + k; everything random about it comes from
// hash3(seed, index, stream) (stable_random.h), so a child depends only on its guides, its index
// and the seed: the same bits on any thread count.
#include "scene/child_params.h"
#include "scene/groom.h"
#include "scene/mesh.h"
#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fg::bvh {
struct Bvh;
}

namespace fg::scene {

// Points every child of `guides` gets (the budget check needs it before generating).
uint64_t child_point_count(const Groom& guides, const ChildParams& p);


// The children of `guides` (which must have a skin and its BVH in interpolated mode; without a
// skin, simple children keep their offset roots). `threads` 0: the hardware's.
Groom generate_children(const Groom& guides, const ChildParams& p, const Mesh* skin,
                        const bvh::Bvh* skin_bvh, unsigned threads = 0, ChildStats* stats = nullptr,
                        std::vector<uint32_t>* guides_of_child = nullptr);
// guides_of_child (tests, inspection): p.guides entries per child index (g * count + k, a
// dropped child's included), the guides it follows (its own in simple mode), kNoGuide unused.

// The children of every groom with a children block, into scene.child_data / child_stats, after
// load_scene_assets (scene_assets.h): first the hair budget (render_limits.h) is checked, so a
// count too large is refused (InputError naming the block and the largest count that fits)
// before any child is generated. Lives above the scene layer: it needs the skin's BVH, which it
// builds unless `skin_bvhs` (one per Scene::meshes entry, prep/strand_prep.h build_skin_bvhs')
// is given.
void add_children(Scene& scene, const std::vector<bvh::Bvh>* skin_bvhs = nullptr);

} // namespace fg::scene
