#pragma once
// A binary BVH as the host builds and queries it. The GPU layout (shaders/shared/bvh_layout.h)
// is derived from it by bvh_pack.h.
//
// nodes[0] is the root. An inner node (count == 0) has its two children at nodes[first] and
// nodes[first + 1]; a leaf (count > 0) owns prims[first .. first + count). prims[] holds the
// primitive ids in leaf order: triangle indices for a skin BVH, the index of a segment's first
// control point for a hair BVH (segment_bvh.h).
#include "bvh/aabb.h"

#include <cstdint>
#include <vector>

namespace fg::bvh {

struct Node {
    Aabb box;
    uint32_t first = 0;
    uint32_t count = 0;
    bool leaf() const { return count != 0; }
};

struct Bvh {
    std::vector<Node> nodes;
    std::vector<uint32_t> prims;
    bool empty() const { return prims.empty(); }
};

} // namespace fg::bvh
