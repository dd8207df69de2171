// The binned SAH builder: structural invariants on real and degenerate inputs, the same tree
// for any thread count, bounded depth and leaf size, and a packed GPU layout that covers every
// primitive once and whose quantized boxes hold the exact ones at any scale.
#include "bvh/bvh_test_scenes.h"

#include "bvh/bvh_build.h"
#include "bvh/bvh_pack.h"
#include "bvh/bvh_stats.h"
#include "bvh/segment_bvh.h"
#include "bvh/triangle_bvh.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <random>

namespace fg::test {
namespace {

using bvh::Aabb;
using bvh::Bvh;

bool contains(const Aabb& outer, const Aabb& inner) {
    return glm::all(glm::lessThanEqual(outer.lo, inner.lo)) && glm::all(glm::greaterThanEqual(outer.hi, inner.hi));
}

// Every primitive in exactly one leaf, every box containing its children and primitives, leaf
// sizes and depth within bounds. Returns the depth.
uint32_t check_structure(const Bvh& b, const std::vector<Aabb>& prims, uint32_t max_leaf, std::size_t expected) {
    EXPECT_EQ(b.prims.size(), expected);
    std::vector<int> seen(prims.size(), 0);
    std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}};
    uint32_t depth = 0;
    std::size_t reached = 0;
    while (!stack.empty()) {
        const auto [i, d] = stack.back();
        stack.pop_back();
        ++reached;
        depth = std::max(depth, d);
        const bvh::Node& n = b.nodes.at(i);
        if (n.leaf()) {
            EXPECT_LE(n.count, max_leaf);
            for (uint32_t k = n.first; k < n.first + n.count; ++k) {
                const uint32_t p = b.prims.at(k);
                ++seen.at(p);
                EXPECT_TRUE(contains(n.box, prims[p])) << "leaf box misses primitive " << p;
            }
        } else {
            for (uint32_t c : {n.first, n.first + 1}) {
                EXPECT_TRUE(contains(n.box, b.nodes.at(c).box)) << "node " << i << " child " << c;
                stack.push_back({c, d + 1});
            }
        }
    }
    EXPECT_EQ(reached, b.nodes.size()) << "every node reachable exactly once";
    std::size_t once = 0;
    for (int s : seen) once += s == 1;
    EXPECT_EQ(once, expected);
    return depth;
}

std::vector<Aabb> triangle_boxes(const scene::Mesh& m) {
    std::vector<Aabb> out(m.triangles.size());
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) out[i].grow(m.positions[m.triangles[i][k]]);
    return out;
}

TEST(BvhBuild, RealSkinHasSoundStructureAndLowSahCost) {
    const scene::Mesh& mesh = shared_mesh("bear/bear.obj");
    const Bvh b = bvh::build_triangle_bvh(mesh);
    const uint32_t depth = check_structure(b, triangle_boxes(mesh), 4, mesh.triangles.size());
    const bvh::BvhStats s = bvh::compute_stats(b, bvh::triangle_build_options());
    EXPECT_EQ(s.depth, depth);
    EXPECT_LE(depth, 40u);
    // A median split tree of this mesh costs about 90; binned SAH should do clearly better.
    EXPECT_LT(s.sah_cost, 70.0) << bvh::format_stats(s);
    EXPECT_NE(bvh::format_stats(s).find("leaves"), std::string::npos);
}

TEST(BvhBuild, SameTreeForAnyThreadCount) {
    const scene::Groom groom = sphere_groom(20000, 4, 0.2f, 0.01f, 0.002f, 1); // 80k segments
    bvh::BuildOptions one = bvh::segment_build_options(), two = one;
    one.threads = 1;
    two.threads = 2;
    const Bvh a = bvh::build_segment_bvh(groom, one), b = bvh::build_segment_bvh(groom, two);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(a.prims, b.prims);
    EXPECT_EQ(std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(bvh::Node)), 0);
    // Segment ids are point indices: every segment's first point appears once.
    std::vector<int> seen(groom.points.size(), 0);
    for (uint32_t p : a.prims) ++seen.at(p);
    std::size_t segments = 0;
    for (std::size_t s = 0; s < groom.strand_count(); ++s)
        for (uint32_t i = groom.strand_offsets[s]; i + 1 < groom.strand_offsets[s + 1]; ++i) {
            EXPECT_EQ(seen[i], 1);
            ++segments;
        }
    EXPECT_EQ(a.prims.size(), segments);
}

// The calibration's tree over runs of segments (bvh/segment_bvh.h): each leaf lists whole runs'
// segments, every segment once, each inside its leaf's box, leaves within the plain limit.
TEST(BvhBuild, ChunkedSegmentTreeHoldsEverySegmentOnce) {
    const scene::Groom groom = sphere_groom(3000, 5, 0.2f, 0.01f, 0.002f, 2); // runs of 3 leave 2
    std::vector<Aabb> boxes(groom.points.size()); // by segment id: its first point
    std::size_t segments = 0;
    for (std::size_t s = 0; s < groom.strand_count(); ++s)
        for (uint32_t i = groom.strand_offsets[s]; i + 1 < groom.strand_offsets[s + 1]; ++i, ++segments)
            for (uint32_t k : {i, i + 1}) {
                boxes[i].grow(groom.points[k] - glm::vec3(groom.radii[k]));
                boxes[i].grow(groom.points[k] + glm::vec3(groom.radii[k]));
            }
    for (uint32_t chunk : {2u, 3u, 8u}) {
        SCOPED_TRACE("chunk " + std::to_string(chunk));
        const Bvh b = bvh::build_segment_bvh(groom, bvh::segment_build_options(), chunk);
        check_structure(b, boxes, bvh::segment_build_options().max_leaf_size, segments);
        // a leaf lists runs of one strand's consecutive segments, each starting at a multiple
        // of the run length along its strand (6 points per strand)
        for (const bvh::Node& n : b.nodes)
            if (n.leaf())
                for (uint32_t k = n.first; k < n.first + n.count; ++k) {
                    if (k == n.first || b.prims[k] != b.prims[k - 1] + 1) {
                        EXPECT_EQ(b.prims[k] % 6 % chunk, 0u) << "a run starts mid-strand at segment " << b.prims[k];
                    }
                }
    }
    // An infinite point: the plain tree leaves out its two segments, and so do the runs,
    // keeping the rest of the strand.
    scene::Groom bad = groom;
    bad.points[6 * 7 + 2].y = std::numeric_limits<float>::infinity();
    std::vector<uint32_t> plain = bvh::build_segment_bvh(bad).prims;
    std::sort(plain.begin(), plain.end());
    EXPECT_EQ(plain.size(), segments - 2);
    for (uint32_t chunk : {2u, 3u, 8u}) {
        std::vector<uint32_t> runs = bvh::build_segment_bvh(bad, bvh::segment_build_options(), chunk).prims;
        std::sort(runs.begin(), runs.end());
        EXPECT_EQ(runs, plain) << "chunk " << chunk;
    }
    // Runs never make a leaf longer than the builder allows: a run longer than the leaf size is
    // cut to it, and the leaf size to the builder's limit.
    bvh::BuildOptions small = bvh::segment_build_options(), large = small;
    small.max_leaf_size = 2;
    large.max_leaf_size = 64; // the builder clamps it to gpu::kBvhMaxLeafSize
    check_structure(bvh::build_segment_bvh(groom, small, 5), boxes, 2, segments);
    check_structure(bvh::build_segment_bvh(groom, large, 2), boxes, gpu::kBvhMaxLeafSize, segments);
}

TEST(BvhBuild, DegenerateInputs) {
    bvh::BuildOptions o;
    o.max_leaf_size = 4;
    EXPECT_TRUE(bvh::build_bvh({}, {}, o).empty());
    // All primitives at one point: median splits still bound the leaves.
    std::vector<Aabb> same(1000);
    for (Aabb& b : same) b.grow(glm::vec3(1, 2, 3));
    check_structure(bvh::build_bvh(same, {}, o), same, 4, same.size());
    // One primitive: a root leaf.
    const Bvh one = bvh::build_bvh(std::span(same).first(1), {}, o);
    ASSERT_EQ(one.nodes.size(), 1u);
    EXPECT_TRUE(one.nodes[0].leaf());
    // Non-finite and empty boxes are left out; the rest is built.
    std::vector<Aabb> mixed(10);
    for (int i = 0; i < 10; ++i) mixed[i].grow(glm::vec3(float(i), 0, 0));
    mixed[3].lo.x = std::numeric_limits<float>::quiet_NaN();
    mixed[4] = Aabb{};
    const Bvh m = bvh::build_bvh(mixed, {}, o);
    EXPECT_EQ(m.prims.size(), 8u);
    // Exponentially spread primitives (a chain that SAH would split one by one) stay within
    // the depth bound, so the GPU stack cannot overflow.
    std::vector<Aabb> chain(3000);
    for (std::size_t i = 0; i < chain.size(); ++i) {
        const float x = std::ldexp(1.0f, static_cast<int>(i % 200) - 100);
        chain[i].grow(glm::vec3(x, float(i / 200), 0));
        chain[i].grow(glm::vec3(x * 1.0001f, float(i / 200), 0));
    }
    const uint32_t depth = check_structure(bvh::build_bvh(chain, {}, o), chain, 4, chain.size());
    EXPECT_LT(depth, 64u);
    EXPECT_THROW(bvh::build_bvh(same, std::vector<glm::vec3>(3), o), std::invalid_argument);
}

// What check_packed found: inner nodes, and the decoded coordinates where the fused and the
// unfused evaluations differ (so that a packer verifying only one would be caught).
struct PackedCheck {
    std::size_t nodes = 0, fused_differs = 0;
    gpu::BvhGridGpu grid{};
};

// Walks the packed nodes beside the host tree: every primitive referenced once, every node reached
// once, leaves matching, and each child's packed box, decoded with the multiply and add fused and
// not, holding the host box and no more than a grid cell (and the roundings) larger on any side.
PackedCheck check_packed(const Bvh& b) {
    const bvh::PackedNodes packed = bvh::pack_nodes(b);
    const std::vector<gpu::BvhNodeGpu>& nodes = packed.nodes;
    EXPECT_EQ(packed.texels().size(), gpu::kBvhGridTexels + nodes.size() * gpu::kBvhNodeTexels);
    EXPECT_EQ(bvh::packed_node_bytes(b), packed.texels().size() * sizeof(glm::uvec4));
    PackedCheck out{nodes.size(), 0, packed.grid};
    std::vector<int> seen(b.prims.size(), 0);
    std::vector<int> visited(nodes.size(), 0);
    std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}}; // packed node, host node
    const glm::vec3 cell = packed.grid.cell;
    // A cell, the product's ulp that the packer's directed rounding gives up (at most 65535 x
    // 2^-23 < 1/64 of a cell), a few ulps of the coordinate for the sum, and the smallest normal
    // float for a result a device could flush to zero.
    auto slack = [&](float exact, int a) {
        const float ulp = std::nextafter(std::fabs(exact), INFINITY) - std::fabs(exact);
        return (1.0f + 1.0f / 64.0f) * cell[a] + 4.0f * ulp + FLT_MIN;
    };
    while (!stack.empty() && !b.empty() && !b.nodes[0].leaf()) {
        const auto [i, h] = stack.back();
        stack.pop_back();
        ++visited.at(i);
        const gpu::BvhNodeGpu& n = nodes[i];
        const bvh::Node& host = b.nodes.at(h);
        for (int side = 0; side < 2; ++side) {
            const uint32_t ref = side ? n.right_ref : n.left_ref;
            const bvh::Node& child = b.nodes.at(host.first + side);
            const glm::uvec3 words = side ? n.right_box : n.left_box;
            const Aabb unfused = bvh::unpack_box(packed.grid, words, false);
            const Aabb fused = bvh::unpack_box(packed.grid, words, true);
            for (int a = 0; a < 3; ++a)
                out.fused_differs += (unfused.lo[a] != fused.lo[a]) + (unfused.hi[a] != fused.hi[a]);
            for (const Aabb& d : {unfused, fused}) {
                EXPECT_TRUE(contains(d, child.box)) << "node " << i << " side " << side;
                for (int a = 0; a < 3; ++a) {
                    EXPECT_LE(child.box.lo[a] - d.lo[a], slack(child.box.lo[a], a)) << "node " << i << " axis " << a;
                    EXPECT_LE(d.hi[a] - child.box.hi[a], slack(child.box.hi[a], a)) << "node " << i << " axis " << a;
                }
            }
            if (ref & gpu::kBvhLeafBit) {
                const uint32_t count = ref >> gpu::kBvhLeafCountShift & 15u;
                const uint32_t first = ref & gpu::kBvhLeafFirstMask;
                EXPECT_EQ(count, child.count);
                EXPECT_EQ(first, child.first);
                for (uint32_t k = first; k < first + count; ++k) ++seen.at(k);
            } else {
                EXPECT_FALSE(child.leaf());
                stack.emplace_back(ref, host.first + side);
            }
        }
    }
    if (!b.empty() && !b.nodes[0].leaf()) {
        for (int v : visited) EXPECT_EQ(v, 1);
        for (int s : seen) EXPECT_EQ(s, 1);
    }
    return out;
}

TEST(BvhPack, NodesReferenceEveryPrimitiveOnceAndHoldTheHostBoxes) {
    const scene::Mesh& mesh = shared_mesh("sintel/sintel.obj");
    const Bvh b = bvh::build_triangle_bvh(mesh);
    EXPECT_GT(check_packed(b).nodes, 1000u);
    const auto tris = bvh::pack_triangles(b, mesh);
    ASSERT_EQ(tris.size(), mesh.triangles.size());
    // Leaf-order triangles carry their mesh index and its vertices.
    for (std::size_t i = 0; i < tris.size(); ++i) {
        EXPECT_EQ(tris[i].triangle, b.prims[i]);
        EXPECT_EQ(tris[i].v2, mesh.positions[mesh.triangles[b.prims[i]][2]]);
    }
    // A single-leaf BVH: one node, its whole box on the left, an empty right leaf.
    scene::Mesh tiny;
    tiny.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tiny.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    tiny.triangles = {{0, 1, 2}};
    const Bvh tiny_bvh = bvh::build_triangle_bvh(tiny);
    const auto tiny_nodes = bvh::pack_nodes(tiny_bvh);
    ASSERT_EQ(tiny_nodes.nodes.size(), 1u);
    EXPECT_EQ(tiny_nodes.nodes[0].left_ref, gpu::kBvhLeafBit | 1u << gpu::kBvhLeafCountShift);
    EXPECT_EQ(tiny_nodes.nodes[0].right_ref, gpu::kBvhLeafBit);
    for (bool fused : {false, true})
        EXPECT_TRUE(contains(bvh::unpack_box(tiny_nodes.grid, tiny_nodes.nodes[0].left_box, fused),
                             tiny_bvh.nodes[0].box));
    EXPECT_EQ(bvh::pack_nodes(Bvh{}).nodes.size(), 1u);
    EXPECT_EQ(bvh::packed_node_bytes(Bvh{}), bvh::pack_nodes(Bvh{}).texels().size() * sizeof(glm::uvec4));
    EXPECT_EQ(bvh::packed_node_bytes(tiny_bvh), tiny_nodes.texels().size() * sizeof(glm::uvec4));
}

// Random boxes about `offset`, `scale` wide, of sizes down to a thousandth of `size` (flat along
// z when asked), in a tree of leaves of 4.
Bvh random_tree(std::mt19937& rng, glm::vec3 offset, float scale, float size, bool flat_z) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<Aabb> boxes(4000);
    for (Aabb& box : boxes) {
        const float s = size * std::pow(10.0f, -3.0f * unit(rng));
        glm::vec3 p(unit(rng), unit(rng), flat_z ? 0.5f : unit(rng));
        p = offset + scale * (2.0f * p - 1.0f);
        box.grow(p);
        box.grow(p + scale * s * glm::vec3(unit(rng), unit(rng), flat_z ? 0.0f : unit(rng)));
    }
    bvh::BuildOptions o;
    o.max_leaf_size = 4;
    return bvh::build_bvh(boxes, {}, o);
}

// The grid's rounding where floats are coarse: boxes far from the origin (the cell below the
// coordinates' ulp), spanning nearly the float range, flat along an axis, tiny (the cell would
// be a denormal, which a device may flush: the packer keeps it normal), and a wide spread of
// sizes; every decoded box must still hold its exact box. Bounds no float cell can span are
// refused, not packed wrong.
TEST(BvhPack, QuantizedBoxesHoldTheirBoxesAtAnyScale) {
    std::mt19937 rng(7);
    struct Case {
        glm::vec3 offset;
        float scale, size;
        bool flat_z;
        bool fused_differs; // the case exercises both evaluations
    };
    for (const Case& c : {Case{{0, 0, 0}, 1.0f, 1e-3f, false, true}, Case{{1e6f, -3e5f, 7e4f}, 1.0f, 1e-4f, false, false},
                          Case{{-2.5e7f, 0, 1}, 1e3f, 1.0f, true, false}, Case{{0, 0, 0}, 1.5e38f, 0.1f, false, true},
                          Case{{-1e-30f, 0, 0}, 1e-30f, 0.3f, false, false},
                          Case{{1e-37f, 1e-37f, 0}, 1e-37f, 0.5f, false, false}}) {
        const Bvh b = random_tree(rng, c.offset, c.scale, c.size, c.flat_z);
        SCOPED_TRACE("offset " + std::to_string(c.offset.x) + " scale " + std::to_string(c.scale));
        const PackedCheck r = check_packed(b);
        EXPECT_GT(r.nodes, 500u);
        if (c.fused_differs) {
            EXPECT_GT(r.fused_differs, 0u);
        }
        for (int a = 0; a < 3; ++a) {
            const float cell = r.grid.cell[a];
            EXPECT_TRUE(cell == 0.0f || cell >= FLT_MIN) << "axis " << a << " cell " << cell;
        }
    }
    EXPECT_THROW(bvh::pack_nodes(random_tree(rng, {1e38f, 0, 0}, 2.2e38f, 0.01f, false)), std::length_error);
    // A hand-made tree whose child pokes out of the root's box cannot be packed on its grid.
    Bvh bad;
    Aabb unit, wide;
    unit.grow(glm::vec3(0.0f));
    unit.grow(glm::vec3(1.0f));
    wide.grow(glm::vec3(0.0f));
    wide.grow(glm::vec3(2.0f));
    bad.nodes = {{unit, 1, 0}, {wide, 0, 1}, {unit, 1, 1}};
    bad.prims = {0, 1};
    EXPECT_THROW(bvh::pack_nodes(bad), std::logic_error);
}

} // namespace
} // namespace fg::test
