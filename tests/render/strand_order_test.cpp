// The cache's tile order (render/strand_order.h): a permutation of the strands that walks from
// each strand to its neighbours, strands without a usable root last, and a plan laid out in it
// the same cache as in strand order, tile for tile (the goldens check the image).
#include "render/cache_plan.h"
#include "render/camera.h"
#include "render/strand_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace fg::test {
namespace {

// `n` strands of `points` points each, straight up from roots scattered in the unit cube (in
// random order, as a grown groom's are).
struct Strands {
    std::vector<glm::vec4> points;
    std::vector<uint32_t> offsets{0};
    render::StrandGeometryView view() const { return {points, offsets}; }
    glm::vec3 root(uint32_t i) const { return glm::vec3(points[offsets[i]]); }
};

Strands scattered(uint32_t n, uint32_t points, uint32_t seed) {
    Strands s;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (uint32_t i = 0; i < n; ++i) {
        const glm::vec3 r(u(rng), u(rng), u(rng));
        for (uint32_t k = 0; k < points; ++k) s.points.emplace_back(r + glm::vec3(0.0f, 0.01f * float(k), 0.0f), 0.001f);
        s.offsets.push_back(uint32_t(s.points.size()));
    }
    return s;
}

double mean_step(const Strands& s, const std::vector<uint32_t>& order) {
    double sum = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k) sum += glm::length(s.root(order[k]) - s.root(order[k - 1]));
    return sum / double(order.size() - 1);
}

TEST(StrandOrder, IsAPermutationThatWalksFromNeighbourToNeighbour) {
    const Strands s = scattered(4096, 3, 7);
    const std::vector<uint32_t> order = render::spatial_strand_order(s.view());
    std::vector<uint32_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (uint32_t i = 0; i < 4096; ++i) ASSERT_EQ(sorted[i], i);
    std::vector<uint32_t> index(4096);
    for (uint32_t i = 0; i < 4096; ++i) index[i] = i;
    // Random roots in a unit cube: about 0.66 apart in index order; a Z-order walk of 4096 of
    // them (cells of 1/16) steps a few cells at a time.
    const double walk = mean_step(s, order), random = mean_step(s, index);
    std::printf("mean step between consecutive roots: %.3f in Z-order, %.3f in index order\n", walk, random);
    EXPECT_LT(walk, random / 5.0);
}

TEST(StrandOrder, StrandsWithoutAUsableRootComeLastInIndexOrder) {
    Strands s = scattered(5, 2, 3);
    s.offsets.push_back(s.offsets.back()); // strand 5: no points
    s.points.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 0.001f); // strand 6: NaN root
    s.points.emplace_back(0.0f, 0.0f, 0.0f, 0.001f);
    s.offsets.push_back(uint32_t(s.points.size()));
    const std::vector<uint32_t> order = render::spatial_strand_order(s.view());
    ASSERT_EQ(order.size(), 7u);
    EXPECT_EQ(order[5], 5u);
    EXPECT_EQ(order[6], 6u);
    EXPECT_TRUE(render::spatial_strand_order({}).empty());
}

TEST(CachePlan, TilesLaidOutInAnyOrderHoldTheSameCache) {
    const Strands s = scattered(300, 4, 11);
    render::CameraDesc desc;
    desc.eye = {0.5f, 0.5f, 3.0f};
    desc.target = {0.5f, 0.5f, 0.5f};
    desc.width = 320;
    desc.height = 240;
    const render::Camera cam = render::Camera::from(desc);
    const render::CacheSettings settings;
    const render::CachePlan plain = render::plan_cache(s.view(), cam, 1e-6f, settings);
    const std::vector<uint32_t> order = render::spatial_strand_order(s.view());
    const render::CachePlan laid = render::plan_cache(s.view(), cam, 1e-6f, settings, order);
    ASSERT_EQ(plain.diffuse_entries, laid.diffuse_entries);
    ASSERT_EQ(plain.specular_entries, laid.specular_entries);
    ASSERT_EQ(plain.entry_owner.size(), laid.entry_owner.size());
    ASSERT_GT(plain.diffuse_entries, 300u);
    std::vector<int> used(laid.entry_owner.size(), 0);
    for (uint32_t i = 0; i < 300; ++i) {
        const gpu::StrandCacheTexel &a = plain.strands[i], &b = laid.strands[i];
        EXPECT_EQ(a.levels, b.levels) << i;
        EXPECT_EQ(a.fractions, b.fractions) << i;
        const uint32_t n_d = b.levels & 0xffffu, n_s = b.levels >> 16;
        for (uint32_t k = 0; k <= n_d; ++k) {
            ++used[b.diffuse_tile + k];
            EXPECT_EQ(laid.entry_owner[b.diffuse_tile + k], i);
        }
        for (uint32_t k = 0; k <= n_s; ++k) {
            ++used[b.specular_tile + k];
            EXPECT_EQ(laid.entry_owner[b.specular_tile + k], i);
        }
    }
    for (std::size_t e = 0; e < used.size(); ++e) ASSERT_EQ(used[e], 1) << "entry " << e << " in one tile";
    EXPECT_NE(plain.strands[order[1]].diffuse_tile, laid.strands[order[1]].diffuse_tile) << "the order is used";
    EXPECT_THROW(render::plan_cache(s.view(), cam, 1e-6f, settings, std::vector<uint32_t>(299, 0)), std::logic_error);
}

} // namespace
} // namespace fg::test
