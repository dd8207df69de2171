#include "bvh/bvh_pack.h"

#include "bvh/segment_bvh.h"
#include "core/finite.h"
#include "core/parallel_for.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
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

// One grid coordinate decoded as lib/bvh_traverse.glsl does, origin + q * cell, in round to
// nearest: the product rounded first (volatile: no contraction here) or fused. What the tests
// compare against; the packer bounds every evaluation (decode_upper, decode_lower).
float decode(float origin, float cell, uint32_t q, bool fused) {
    if (fused) return std::fma(float(q), cell, origin);
    volatile float product = float(q) * cell;
    return origin + product;
}

// The next float above (below) f, for f not NaN: std::nextafter without its library call, which
// packing a large tree would otherwise spend most of its time in.
float next_up(float f) {
    if (f == INFINITY) return f;
    if (f == 0.0f) return FLT_TRUE_MIN;
    const uint32_t bits = std::bit_cast<uint32_t>(f);
    return std::bit_cast<float>(f > 0.0f ? bits + 1 : bits - 1);
}
float next_down(float f) { return -next_up(-f); }

// The float nearest x at least (up) or at most (down) x.
float round_up(double x) {
    const float f = float(x);
    return double(f) < x ? next_up(f) : f;
}
float round_down(double x) {
    const float f = float(x);
    return double(f) > x ? next_down(f) : f;
}
// o + p rounded up or down: the double sum and its error (Knuth's TwoSum) hold the exact sum.
float sum_rounded(float o, float p, bool up) {
    if (std::isinf(p)) return p;
    const double a = o, b = p, s = a + b, t = s - a, e = (a - (s - t)) + (b - t);
    float f = float(s);
    if (up && (double(f) < s || (double(f) == s && e > 0.0))) f = next_up(f);
    if (!up && (double(f) > s || (double(f) == s && e < 0.0))) f = next_down(f);
    return f;
}
// Bounds on every way a device may evaluate origin + q * cell: fused or not, each rounding to
// nearest or toward zero (Vulkan leaves the mode to the implementation), a result below the
// smallest normal flushed to zero. float(q) * cell is exact in double (16 + 24 bits).
float decode_upper(float origin, float cell, uint32_t q) {
    const float r = sum_rounded(origin, round_up(double(q) * double(cell)), true);
    return r < 0.0f && r > -FLT_MIN ? 0.0f : r;
}
float decode_lower(float origin, float cell, uint32_t q) {
    const float r = sum_rounded(origin, round_down(double(q) * double(cell)), false);
    return r > 0.0f && r < FLT_MIN ? 0.0f : r;
}

// The first q in [lo, hi] where `past` holds, for a `past` that once true stays true as q grows
// (hi when it holds nowhere before).
template <class Past> uint32_t first_past(uint32_t lo, uint32_t hi, Past past) {
    while (lo < hi) {
        const uint32_t mid = lo + (hi - lo) / 2;
        if (past(mid)) hi = mid;
        else lo = mid + 1;
    }
    return lo;
}

// A q whose decoded value, any way, is at most v (quantize_lo) or at least v (quantize_hi):
// the real-valued estimate, which is the tightest such q but where the double quotient rounds
// across an integer, checked; else the next one in; else a bisection (both bounds grow with q).
// The grid makes q = 0 decode to at most and kBvhGridSteps to at least every coordinate within
// the root's box (pack_box checks that the box is).
uint32_t quantize_lo(float v, float origin, float cell) {
    if (!(cell > 0.0f)) return 0;
    const double guess = std::floor((double(v) - double(origin)) / double(cell));
    const uint32_t q = uint32_t(std::clamp(guess, 0.0, double(gpu::kBvhGridSteps)));
    if (decode_upper(origin, cell, q) <= v) return q;
    if (decode_upper(origin, cell, q - 1) <= v) return q - 1; // q > 0: q = 0 passed above
    // The last q still at most v: one before the first past it, which lies in [1, q - 1].
    return first_past(1, q - 1, [&](uint32_t m) { return decode_upper(origin, cell, m) > v; }) - 1;
}
uint32_t quantize_hi(float v, float origin, float cell) {
    if (!(cell > 0.0f)) return 0;
    const double guess = std::ceil((double(v) - double(origin)) / double(cell));
    const uint32_t q = uint32_t(std::clamp(guess, 0.0, double(gpu::kBvhGridSteps)));
    if (decode_lower(origin, cell, q) >= v) return q;
    if (decode_lower(origin, cell, q + 1) >= v) return q + 1; // q < top: top passed above
    return first_past(q + 2, gpu::kBvhGridSteps, [&](uint32_t m) { return decode_lower(origin, cell, m) >= v; });
}

// The grid over `root`: per axis an origin at most its low corner and a cell whose top step
// decodes, any way, to at least the high corner. Both are normal floats or zero, which no device
// flushes: a flat axis gets cell 0 (every coordinate on it decodes to the origin, exactly), a
// tiny one the smallest normal cell.
gpu::BvhGridGpu make_grid(const Aabb& root) {
    gpu::BvhGridGpu g{};
    if (root.empty() || !finite(root.lo) || !finite(root.hi)) return g;
    for (int a = 0; a < 3; ++a) {
        const float lo = root.lo[a];
        g.origin[a] = std::fabs(lo) >= FLT_MIN || lo == 0.0f ? lo : lo > 0.0f ? 0.0f : -FLT_MIN;
        const double extent = double(root.hi[a]) - double(g.origin[a]);
        if (extent == 0.0) continue;
        float cell = std::max(float(extent / double(gpu::kBvhGridSteps)), FLT_MIN);
        while (decode_lower(g.origin[a], cell, gpu::kBvhGridSteps) < root.hi[a]) {
            // Past this the product may round to FLT_MAX (toward zero), and no cell reaches hi.
            if (cell > FLT_MAX / float(gpu::kBvhGridSteps))
                throw std::length_error("BVH packing: the scene's bounds span more than a float can bound (" +
                                        std::to_string(extent) + " along an axis)");
            cell = next_up(cell * (1.0f + 0x1p-20f));
        }
        g.cell[a] = cell;
    }
    return g;
}

glm::uvec3 pack_box(const gpu::BvhGridGpu& g, const Aabb& root, const Aabb& box) {
    // A child outside its root (a Bvh built by hand wrongly) would be packed smaller than it is.
    if (!(glm::all(glm::lessThanEqual(root.lo, box.lo)) && glm::all(glm::lessThanEqual(box.hi, root.hi))))
        throw std::logic_error("BVH packing: a node's box is not inside the root's box");
    glm::uvec3 lo(0u), hi(0u);
    for (int a = 0; a < 3; ++a) {
        lo[a] = quantize_lo(box.lo[a], g.origin[a], g.cell[a]);
        hi[a] = quantize_hi(box.hi[a], g.origin[a], g.cell[a]);
    }
    return {lo.x | lo.y << 16, lo.z | hi.x << 16, hi.y | hi.z << 16};
}

void set_child(const gpu::BvhGridGpu& grid, const Aabb& root, const Node& child,
               const std::vector<uint32_t>& gpu_index, glm::uvec3& box, uint32_t& ref, uint32_t host_index) {
    box = pack_box(grid, root, child.box);
    ref = child.leaf() ? leaf_ref(child.first, child.count) : gpu_index[host_index];
}

} // namespace

std::vector<glm::uvec4> PackedNodes::texels() const {
    std::vector<glm::uvec4> out;
    out.reserve(gpu::kBvhGridTexels + nodes.size() * gpu::kBvhNodeTexels);
    out.emplace_back(glm::floatBitsToUint(grid.origin), 0u);
    out.emplace_back(glm::floatBitsToUint(grid.cell), 0u);
    for (const gpu::BvhNodeGpu& n : nodes) {
        out.emplace_back(n.left_box, n.left_ref);
        out.emplace_back(n.right_box, n.right_ref);
    }
    return out;
}

Aabb unpack_box(const gpu::BvhGridGpu& grid, const glm::uvec3& words, bool fused) {
    const glm::uvec3 lo(words.x & 0xffffu, words.x >> 16, words.y & 0xffffu);
    const glm::uvec3 hi(words.y >> 16, words.z & 0xffffu, words.z >> 16);
    Aabb b;
    for (int a = 0; a < 3; ++a) {
        b.lo[a] = decode(grid.origin[a], grid.cell[a], lo[a], fused);
        b.hi[a] = decode(grid.origin[a], grid.cell[a], hi[a], fused);
    }
    return b;
}

std::size_t packed_node_bytes(const Bvh& bvh) {
    const std::size_t inner =
        std::size_t(std::count_if(bvh.nodes.begin(), bvh.nodes.end(), [](const Node& n) { return !n.leaf(); }));
    return (gpu::kBvhGridTexels + gpu::kBvhNodeTexels * std::max<std::size_t>(inner, 1)) * sizeof(glm::uvec4);
}

PackedNodes pack_nodes(const Bvh& bvh) {
    PackedNodes out;
    if (!bvh.empty()) out.grid = make_grid(bvh.nodes[0].box);
    if (bvh.empty() || bvh.nodes[0].leaf()) {
        // One node: the whole BVH as its left leaf (or nothing), an empty right leaf.
        gpu::BvhNodeGpu n{};
        n.left_ref = gpu::kBvhLeafBit;
        if (!bvh.empty()) {
            const Node& root = bvh.nodes[0];
            n.left_box = pack_box(out.grid, root.box, root.box);
            n.left_ref = leaf_ref(root.first, root.count);
        }
        n.right_box = n.left_box;
        n.right_ref = gpu::kBvhLeafBit;
        out.nodes.push_back(n);
        return out;
    }
    // Inner nodes keep their host order (depth-first from the builder), numbered densely.
    std::vector<uint32_t> gpu_index(bvh.nodes.size(), 0);
    uint32_t inner = 0;
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i)
        if (!bvh.nodes[i].leaf()) gpu_index[i] = inner++;
    out.nodes.resize(inner);
    // On every thread (each node its own slot): the quantization's exact roundings cost about
    // 0.2 s of one thread for a furball's 440k hair nodes.
    const Aabb& root = bvh.nodes[0].box;
    parallel_for(bvh.nodes.size(), [&](std::size_t i) {
        const Node& n = bvh.nodes[i];
        if (n.leaf()) return;
        gpu::BvhNodeGpu& g = out.nodes[gpu_index[i]];
        set_child(out.grid, root, bvh.nodes[n.first], gpu_index, g.left_box, g.left_ref, n.first);
        set_child(out.grid, root, bvh.nodes[n.first + 1], gpu_index, g.right_box, g.right_ref, n.first + 1);
    }, 0, 4096);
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
