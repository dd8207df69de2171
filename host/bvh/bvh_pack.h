#pragma once
// A host Bvh turned into the texels of shaders/shared/bvh_layout.h: inner nodes with both
// children's boxes, primitives gathered in leaf order. Pure functions, tested without a device;
// gpu_bvh.h uploads what they return.
#include "bvh/bvh.h"
#include "bvh_layout.h"
#include "scene/groom.h"
#include "scene/mesh.h"

#include <vector>

namespace fg::bvh {

// The node buffer: the grid the child boxes are quantized on (it spans the root's box) and the
// inner nodes, never empty: a single-leaf or empty BVH gives one node (see bvh_layout.h).
struct PackedNodes {
    gpu::BvhGridGpu grid{};
    std::vector<gpu::BvhNodeGpu> nodes;
    std::vector<glm::uvec4> texels() const; // the grid's texels, then the nodes'
};
PackedNodes pack_nodes(const Bvh& bvh);
// The size of pack_nodes(bvh).texels() in bytes, without packing.
std::size_t packed_node_bytes(const Bvh& bvh);

// A child's packed box (BvhNodeGpu::left_box or right_box) decoded as the traversal decodes it,
// with the multiply and add fused or not: the packer makes both hold the exact box.
Aabb unpack_box(const gpu::BvhGridGpu& grid, const glm::uvec3& words, bool fused);

// One entry per Bvh::prims slot (at least one: an unused zero entry for an empty BVH, since a
// buffer cannot be empty).
std::vector<gpu::SkinTriangleGpu> pack_triangles(const Bvh& bvh, const scene::Mesh& mesh);
std::vector<gpu::HairSegmentGpu> pack_segments(const Bvh& bvh, const scene::Groom& groom);
std::vector<gpu::HairSegmentIdGpu> pack_segment_ids(const Bvh& bvh, const scene::Groom& groom);

} // namespace fg::bvh
