// The auto layer's bake (render/occlusion_density.h) and calibration (render/layer_calibration.h)
// run on threads: each strand's column, each skin corner's and each calibration ray is computed
// on its own and summed in a fixed order, so the tables are the same to the bit on one thread
// as on several (the grid layer's calibration too). A race or an order that depends on the
// schedule fails this.
#include "bvh/segment_bvh.h"
#include "bvh/triangle_bvh.h"
#include "render/layer_calibration.h"
#include "render/occlusion_density.h"
#include "render/occlusion_grid.h"
#include "render/scene_upload.h"
#include "render_layout.h"
#include "scene/mesh.h"

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <random>

namespace fg::test {
namespace {

// Bent strands of random tilt on a flat patch of skin (z = 0, [-1, 1]^2), clumped in places.
render::HairArrays make_hair(uint32_t strands, uint32_t seed) {
    render::HairArrays h;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
    constexpr uint32_t kPoints = 6;
    for (uint32_t s = 0; s < strands; ++s) {
        const double th = 0.6 * u01(rng), phi = 2.0 * std::numbers::pi * u01(rng), bend = 0.8 * u01(rng);
        glm::dvec3 root(u(rng), u(rng), 0.0);
        if (s % 3 == 0) root *= 0.3; // a denser clump in the middle
        const uint32_t first = uint32_t(h.points.size());
        h.strand_offsets.push_back(first);
        glm::dvec3 p = root;
        for (uint32_t i = 0; i < kPoints; ++i) {
            const double t = double(i) / double(kPoints - 1);
            const double a = th + bend * t;
            const glm::dvec3 dir(std::sin(a) * std::cos(phi), std::sin(a) * std::sin(phi), std::cos(a));
            h.points.emplace_back(glm::vec3(p), 0.004f);
            h.tangents.emplace_back(glm::vec3(dir), float(t));
            h.frames.emplace_back(1.0f, 0.0f, 0.0f, float(t));
            h.point_strand.push_back(s);
            p += dir * 0.08;
        }
        h.strands.emplace_back(first, kPoints, s, 0u);
        h.strand_normals.emplace_back(0.0f, 0.0f, 1.0f, 1.0f);
    }
    h.strand_offsets.push_back(uint32_t(h.points.size()));
    return h;
}

scene::Mesh make_skin() {
    scene::Mesh m;
    constexpr int kN = 8;
    for (int y = 0; y <= kN; ++y)
        for (int x = 0; x <= kN; ++x) {
            m.positions.emplace_back(-1.2f + 2.4f * float(x) / kN, -1.2f + 2.4f * float(y) / kN, 0.0f);
            m.normals.emplace_back(0.0f, 0.0f, 1.0f);
        }
    for (uint32_t y = 0; y < kN; ++y)
        for (uint32_t x = 0; x < kN; ++x) {
            const uint32_t a = y * (kN + 1) + x, b = a + 1, c = a + kN + 1, d = c + 1;
            m.triangles.emplace_back(a, b, d);
            m.triangles.emplace_back(a, d, c);
        }
    return m;
}

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}


// The grid from its definition (occlusion_grid.h), serially and without the bake's single pass
// or runs of rows: every strand's splats in order into a map of voxels, the voxel grown by 1.25
// until the bricks the splats reach fit max_bricks.
render::OcclusionGrid reference_grid(const render::HairArrays& hair, const scene::Mesh& skin, float thickness,
                                     std::size_t max_bricks) {
    constexpr uint32_t kSide = gpu::kLayerBrickSide;
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec4& p : hair.points) lo = glm::min(lo, glm::vec3(p)), hi = glm::max(hi, glm::vec3(p));
    const double r = render::layer_neighbourhood_radius(hair, &skin), h = thickness;
    const float longest = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    float voxel = std::max(float(std::clamp(0.25 * r, h / 24.0, h / 8.0)), longest / float(gpu::kLayerMaxVoxelsPerAxis));
    for (;; voxel *= 1.25f) {
        render::OcclusionGrid g;
        g.origin = lo - glm::vec3(voxel);
        g.voxel = voxel;
        const glm::uvec3 bricks(glm::max(glm::ceil(((hi - lo) / voxel + 2.0f) / float(kSide)), glm::vec3(1.0f)));
        g.voxels = bricks * kSide;
        std::map<std::size_t, std::array<float, 7>> sums; // by brick, then voxel in the brick (x fastest)
        for (std::size_t s = 0; s < hair.strand_count(); ++s)
            for (uint32_t i = hair.strands[s].x; i + 1 < hair.strands[s].x + hair.strands[s].y; ++i) {
                const glm::vec3 a(hair.points[i]), b(hair.points[i + 1]);
                const float l = glm::length(b - a), ld = l * (hair.points[i].w + hair.points[i + 1].w);
                const glm::vec3 t = (b - a) / l;
                const float parts[7] = {1.0f, 1.0f - t.x * t.x, 1.0f - t.y * t.y, 1.0f - t.z * t.z,
                                        -t.x * t.y, -t.x * t.z, -t.y * t.z};
                const uint32_t pieces = std::max(1u, uint32_t(std::ceil(l / (0.25f * voxel))));
                for (uint32_t k = 0; k < pieces; ++k) {
                    const glm::vec3 c = (glm::mix(a, b, (float(k) + 0.5f) / float(pieces)) - g.origin) / voxel - 0.5f;
                    const glm::ivec3 i0(glm::floor(c));
                    const glm::vec3 f = c - glm::vec3(i0);
                    for (int dz = 0; dz < 2; ++dz)
                        for (int dy = 0; dy < 2; ++dy)
                            for (int dx = 0; dx < 2; ++dx) {
                                const glm::ivec3 v = i0 + glm::ivec3(dx, dy, dz);
                                if (glm::any(glm::lessThan(v, glm::ivec3(0))) ||
                                    glm::any(glm::greaterThanEqual(glm::uvec3(v), g.voxels)))
                                    continue;
                                const float w = (dx ? f.x : 1.0f - f.x) * (dy ? f.y : 1.0f - f.y) * (dz ? f.z : 1.0f - f.z);
                                const glm::uvec3 bv = glm::uvec3(v) / kSide, in = glm::uvec3(v) % kSide;
                                const std::size_t key = ((std::size_t(bv.z) * bricks.y + bv.y) * bricks.x + bv.x) * 64 +
                                                        (in.z * kSide + in.y) * kSide + in.x;
                                std::array<float, 7>& e = sums[key];
                                for (int q = 0; q < 7; ++q) e[q] += w * (ld / float(pieces)) * parts[q];
                            }
                }
            }
        g.brick_index.assign(std::size_t(bricks.x) * bricks.y * bricks.z, 0u);
        uint32_t kept = 0;
        for (const auto& [key, e] : sums)
            if (g.brick_index[key / 64] == 0) g.brick_index[key / 64] = ++kept;
        if (kept > max_bricks) continue;
        g.texels.assign(std::size_t(kept) * 64, glm::uvec4(0u));
        const double inv_v4 = 1.0 / std::pow(double(voxel), 4.0);
        for (const auto& [key, e] : sums) {
            const double m = double(e[0]) * inv_v4;
            auto c = [&](int q) { return float(m * double(e[std::size_t(q)])); };
            auto pack = [](float x, float y) { return glm::packHalf2x16(glm::vec2(x, y)); };
            g.texels[std::size_t(g.brick_index[key / 64] - 1) * 64 + key % 64] =
                glm::uvec4(pack(c(1), c(2)), pack(c(3), c(4)), pack(c(5), c(6)), 0u);
        }
        return g;
    }
}

TEST(AutoLayerThreads, BakeAndCalibrationAreTheSameOnOneThreadAsOnSeveral) {
    const render::HairArrays hair = make_hair(6000, 7);
    const scene::Mesh skin = make_skin();
    const render::OcclusionDensity one = render::bake_occlusion_density(hair, &skin, 1);
    const render::OcclusionDensity many = render::bake_occlusion_density(hair, &skin, 3);
    ASSERT_GT(one.radius, 0.0);
    ASSERT_GT(one.median_depth, 0.0);
    EXPECT_TRUE(same_bits(one.strand_texels, many.strand_texels));
    EXPECT_TRUE(same_bits(one.skin_texels, many.skin_texels));
    EXPECT_EQ(one.median_depth, many.median_depth);

    const scene::Groom groom = render::groom_of(hair);
    const bvh::Bvh hair_bvh = bvh::build_segment_bvh(groom);
    const bvh::Bvh skin_bvh = bvh::build_triangle_bvh(skin);
    render::CalibrationOptions o;
    o.points = 1500;
    o.threads = 1;
    const render::LayerCalibration c1 = render::calibrate_layer(hair, groom, hair_bvh, one, &skin, &skin_bvh, o);
    o.threads = 3;
    const render::LayerCalibration c3 = render::calibrate_layer(hair, groom, hair_bvh, one, &skin, &skin_bvh, o);
    ASSERT_GT(c1.traced, 0u);
    EXPECT_EQ(c1.traced, c3.traced);
    EXPECT_EQ(c1.rays, c3.rays);
    EXPECT_TRUE(same_bits(c1.omega, c3.omega));
    // Some bin was decided by its rays (not all filled in): the comparison compares something.
    uint32_t decided = 0;
    for (uint32_t r : c1.rays) decided += r > 0 ? 1u : 0u;
    EXPECT_GT(decided, 4u);

    // The grid layer's calibration (the march instead of the column) on threads too.
    const render::OcclusionGrid grid = render::bake_occlusion_grid(hair, &skin, 0.4f, 1);
    ASSERT_FALSE(grid.empty());
    const render::OcclusionGrid grid3 = render::bake_occlusion_grid(hair, &skin, 0.4f, 3);
    EXPECT_TRUE(same_bits(grid.brick_index, grid3.brick_index));
    EXPECT_TRUE(same_bits(grid.texels, grid3.texels));
    o.threads = 1;
    const render::LayerCalibration g1 = render::calibrate_layer(hair, groom, hair_bvh, grid, &skin, &skin_bvh, o);
    o.threads = 3;
    const render::LayerCalibration g3 = render::calibrate_layer(hair, groom, hair_bvh, grid, &skin, &skin_bvh, o);
    EXPECT_GT(g1.traced, 0u);
    EXPECT_EQ(g1.rays, g3.rays);
    EXPECT_TRUE(same_bits(g1.omega, g3.omega));
    EXPECT_FALSE(same_bits(g1.omega, c1.omega)); // the grid's depths, not the column's
}

// The grid's single pass over runs of rows (and its counting passes where the voxel has to grow)
// gives the definition's grid to the bit, on any number of threads.
TEST(AutoLayerThreads, GridBakeIsItsDefinitionToTheBit) {
    static_assert(gpu::kLayerBrickSide * gpu::kLayerBrickSide * gpu::kLayerBrickSide == 64);
    const render::HairArrays hair = make_hair(3000, 11);
    const scene::Mesh skin = make_skin();
    const render::OcclusionGrid fine = reference_grid(hair, skin, 0.4f, gpu::kLayerMaxBricks);
    const std::size_t fine_bricks = fine.texels.size() / 64;
    ASSERT_GT(fine_bricks, 16u);
    // Half the bricks as the cap: the voxel grows at least once.
    const render::OcclusionGrid coarse = reference_grid(hair, skin, 0.4f, fine_bricks / 2);
    ASSERT_GT(coarse.voxel, fine.voxel);
    for (unsigned threads : {1u, 3u}) {
        SCOPED_TRACE(threads);
        for (const render::OcclusionGrid* want : {&fine, &coarse}) {
            const std::size_t cap = want == &fine ? std::size_t(gpu::kLayerMaxBricks) : fine_bricks / 2;
            const render::OcclusionGrid got = render::bake_occlusion_grid(hair, &skin, 0.4f, threads, cap);
            EXPECT_EQ(got.voxel, want->voxel);
            EXPECT_EQ(got.origin, want->origin);
            EXPECT_EQ(got.voxels, want->voxels);
            EXPECT_TRUE(same_bits(got.brick_index, want->brick_index));
            EXPECT_TRUE(same_bits(got.texels, want->texels));
        }
    }
}

} // namespace
} // namespace fg::test
