#pragma once
// The generic BVH builder: binned SAH (Wald 2007) over primitive boxes and centroids. Iterative,
// no allocation per node; the top of the tree is split on one thread, then the subtrees below
// kParallelSubtreeSize primitives are built on `threads` threads and stitched back in a fixed
// order, so the tree (node order included) is the same for any thread count.
#include "bvh/bvh.h"
#include "bvh_layout.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>

namespace fg::bvh {

struct BuildOptions {
    uint32_t bins = 16;          // per axis, all three axes binned; 4..64
    uint32_t max_leaf_size = 8;  // a leaf never holds more; clamped to 15 (bvh_layout.h)
    float node_cost = 1.0f;      // SAH: cost of visiting a node relative to one primitive test
    float primitive_cost = 1.0f;
    uint32_t max_depth = 64;     // the GPU traversal stack (kBvhStackSize) bounds it; at most 64
    uint32_t threads = 1;        // 0: one per hardware thread
};

// Whether build_bvh keeps a primitive with this box and centroid: both finite, the box not empty.
bool kept_primitive(const Aabb& box, const glm::vec3& centroid);

// The leaf size build_bvh builds with: options.max_leaf_size clamped to [1, gpu::kBvhMaxLeafSize].
uint32_t leaf_size_limit(const BuildOptions& options);

// Primitives whose box is empty or not finite are left out of the tree (kept_primitive). A leaf
// holds at most gpu::kBvhMaxLeafSize (bvh_layout.h: the traversal packs a leaf in a word), to
// which max_leaf_size is clamped. `centroids` may be empty, then box centres are used. Throws
// std::invalid_argument when the sizes disagree.
Bvh build_bvh(std::span<const Aabb> bounds, std::span<const glm::vec3> centroids,
              const BuildOptions& options = {});

} // namespace fg::bvh
