#include "bvh/bvh_pack.h"

#include "bvh/segment_bvh.h"

#include <stdexcept>
#include <string>

namespace fg::bvh {
namespace {

// A leaf ref packs its count and first primitive (bvh_layout.h), which must fit their bits.
uint32_t leaf_ref(uint32_t first, uint32_t count) {
    if (count > gpu::kBvhMaxLeafSize || first + count > gpu::kBvhMaxPrimitives)
        throw std::length_error("BVH leaf of " + std::to_string(count) + " primitives at " +
                                std::to_string(first) + " exceeds the GPU layout's limits");
    return gpu::kBvhLeafBit | (count << gpu::kBvhLeafCountShift) | first;
}

void set_child(const Node& child, const std::vector<uint32_t>& gpu_index, glm::vec3& lo, glm::vec3& hi,
               uint32_t& ref, uint32_t& count, uint32_t host_index) {
    lo = child.box.lo;
    hi = child.box.hi;
    ref = child.leaf() ? leaf_ref(child.first, child.count) : gpu_index[host_index];
    count = child.leaf() ? child.count : 0u;
}

} // namespace

std::vector<gpu::BvhNodeGpu> pack_nodes(const Bvh& bvh) {
    std::vector<gpu::BvhNodeGpu> out;
    if (bvh.empty() || bvh.nodes[0].leaf()) {
        // One node: the whole BVH as its left leaf (or nothing), an empty right leaf.
        gpu::BvhNodeGpu n{};
        if (!bvh.empty()) {
            const Node& root = bvh.nodes[0];
            n.left_lo = root.box.lo;
            n.left_hi = root.box.hi;
            n.left_ref = leaf_ref(root.first, root.count);
            n.left_count = root.count;
        } else {
            n.left_ref = gpu::kBvhLeafBit;
        }
        n.right_lo = n.left_lo;
        n.right_hi = n.left_hi;
        n.right_ref = gpu::kBvhLeafBit;
        n.right_count = 0;
        out.push_back(n);
        return out;
    }
    // Inner nodes keep their host order (depth-first from the builder), numbered densely.
    std::vector<uint32_t> gpu_index(bvh.nodes.size(), 0);
    uint32_t inner = 0;
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i)
        if (!bvh.nodes[i].leaf()) gpu_index[i] = inner++;
    out.resize(inner);
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const Node& n = bvh.nodes[i];
        if (n.leaf()) continue;
        gpu::BvhNodeGpu& g = out[gpu_index[i]];
        set_child(bvh.nodes[n.first], gpu_index, g.left_lo, g.left_hi, g.left_ref, g.left_count, n.first);
        set_child(bvh.nodes[n.first + 1], gpu_index, g.right_lo, g.right_hi, g.right_ref, g.right_count,
                  n.first + 1);
    }
    return out;
}

std::vector<gpu::SkinTriangleGpu> pack_triangles(const Bvh& bvh, const scene::Mesh& mesh) {
    std::vector<gpu::SkinTriangleGpu> out(std::max<std::size_t>(bvh.prims.size(), 1), gpu::SkinTriangleGpu{});
    for (std::size_t i = 0; i < bvh.prims.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[bvh.prims[i]];
        out[i] = {mesh.positions[t[0]], bvh.prims[i], mesh.positions[t[1]], 0u, mesh.positions[t[2]], 0u};
    }
    return out;
}

std::vector<gpu::HairSegmentGpu> pack_segments(const Bvh& bvh, const scene::Groom& groom) {
    std::vector<gpu::HairSegmentGpu> out(std::max<std::size_t>(bvh.prims.size(), 1), gpu::HairSegmentGpu{});
    for (std::size_t i = 0; i < bvh.prims.size(); ++i) {
        const uint32_t p = bvh.prims[i];
        out[i] = {groom.points[p], groom.radii[p], groom.points[p + 1], groom.radii[p + 1]};
    }
    return out;
}

std::vector<gpu::HairSegmentIdGpu> pack_segment_ids(const Bvh& bvh, const scene::Groom& groom) {
    const std::vector<uint32_t> strand = strand_of_points(groom);
    std::vector<gpu::HairSegmentIdGpu> out(std::max<std::size_t>(bvh.prims.size(), 1),
                                           gpu::HairSegmentIdGpu{gpu::kBvhNoHit, gpu::kBvhNoHit});
    for (std::size_t i = 0; i < bvh.prims.size(); ++i) out[i] = {bvh.prims[i], strand[bvh.prims[i]]};
    return out;
}

} // namespace fg::bvh
