#pragma once
// The hair BVH: one primitive per segment (two consecutive control points of a strand) with its
// radii. Bvh::prims hold each segment's id: the index of its first control point in
// Groom::points, so points[id] and points[id + 1] are its ends.
//
// Hair primitive: the round cone, a sphere of linearly varying radius swept from (p0, r0) to
// (p1, r1), the same shape as Embree's round linear curves. It is round and view-independent,
// so an occlusion ray sees the same strand from every gather direction (a camera-facing ribbon
// would change width with the ray, and be invisible edge-on to rays along the strand), and its
// spherical ends close the joints between segments with no cracks or overlaps to patch (a
// plain cylinder leaves gaps at bends).
#include "bvh/bvh.h"
#include "bvh/bvh_build.h"
#include "scene/groom.h"

#include <vector>

namespace fg::bvh {

// Leaves of up to 8 segments with a node step priced at 2 segment tests: on lavapipe this
// traces the furball as fast as 1:1 pricing (whose leaves average 1.3 segments) with half the
// nodes, so the build takes ~20% less time and the nodes half the memory (measured,
// docs/benchmarks.md, with the nodes of 4 float texels; not measured again on 2-texel nodes).
inline BuildOptions segment_build_options() {
    BuildOptions o;
    o.max_leaf_size = 8;
    o.node_cost = 2.0f;
    return o;
}

// `chunk` > 1 (at most max_leaf_size): the tree is built over runs of up to `chunk` consecutive
// segments of a strand (a box each), leaves of at most max_leaf_size / chunk runs, and each leaf
// then lists its runs' segments: a faster build (fewer primitives) of a tree with looser leaves.
// Queries run the same segment tests in another order, so they find the same hits, up to what
// any two trees may differ by: a hit within rounding of a box's face or of tmax (the traversal
// culls a box whose rounded entry is not below tmax), or an exact tie of two distances.
Bvh build_segment_bvh(const scene::Groom& groom, const BuildOptions& options = segment_build_options(),
                      uint32_t chunk = 1);

// The strand of every control point (for packing segment ids).
std::vector<uint32_t> strand_of_points(const scene::Groom& groom);

} // namespace fg::bvh
