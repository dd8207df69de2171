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
#include "scene/groom.h"
#include "scene/mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fg::bvh {
struct Bvh;
}

namespace fg::scene {

enum class ChildMode { Simple, Interpolated };

// Defaults and bounds in one place (children_json.cpp and docs/scene-format.md follow them).
inline constexpr uint32_t kMaxChildrenPerGuide = 1000;
inline constexpr uint32_t kDefaultChildPoints = 8;
inline constexpr uint32_t kMaxChildPoints = 256;
inline constexpr uint32_t kDefaultChildGuides = 4;
inline constexpr uint32_t kMaxChildGuides = 16;

struct ChildParams {
    uint32_t count = 0;              // children per guide; 0: the guides only
    ChildMode mode = ChildMode::Simple;
    float radius = 0;                // root offsets: a disk of this radius, scene units
    float tip_spread = 0;            // simple: the offset grows to (1 + tip_spread) at the tip
    uint32_t guides = kDefaultChildGuides; // interpolated: guides blended per child
    float clump = 0;                 // [0, 1]: pull toward the own guide at the tip
    float clump_shape = 1;           // clump(s) = clump * s^clump_shape
    float length_variation = 0;      // [0, 1): length fraction uniform in [1 - v, 1]
    float thickness = 0.5f;          // (0, 1]: child radius / guide radius at the same s
    float thickness_variation = 0;   // [0, 1): thickness scaled by uniform [1 - v, 1]
    uint32_t points = 0;             // per child; 0: max(guide points, kDefaultChildPoints)
    uint64_t seed = 1;
    bool keep_guides = true;         // the guides render too
};

// Points every child of `guides` gets (the budget check needs it before generating).
uint64_t child_point_count(const Groom& guides, const ChildParams& p);

struct ChildStats {
    std::size_t children = 0;
    std::size_t dropped = 0;  // children left with fewer than two distinct points
    double seconds = 0;      // wall
    double cpu_seconds = 0;  // the process's CPU time over the generation, all threads
    unsigned threads = 0;
};

inline constexpr uint32_t kNoGuide = 0xffffffffu;

// The children of `guides` (which must have a skin and its BVH in interpolated mode; without a
// skin, simple children keep their offset roots). `threads` 0: the hardware's.
Groom generate_children(const Groom& guides, const ChildParams& p, const Mesh* skin,
                        const bvh::Bvh* skin_bvh, unsigned threads = 0, ChildStats* stats = nullptr,
                        std::vector<uint32_t>* guides_of_child = nullptr);
// guides_of_child (tests, inspection): p.guides entries per child index (g * count + k, a
// dropped child's included), the guides it follows (its own in simple mode), kNoGuide unused.

} // namespace fg::scene
