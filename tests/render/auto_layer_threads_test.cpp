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
#include "scene/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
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
    const render::LayerCalibration c1 = render::calibrate_layer(hair, groom, hair_bvh, &one, &skin, &skin_bvh, o);
    o.threads = 3;
    const render::LayerCalibration c3 = render::calibrate_layer(hair, groom, hair_bvh, &one, &skin, &skin_bvh, o);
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
    o.grid = &grid;
    o.threads = 1;
    const render::LayerCalibration g1 = render::calibrate_layer(hair, groom, hair_bvh, nullptr, &skin, &skin_bvh, o);
    o.threads = 3;
    const render::LayerCalibration g3 = render::calibrate_layer(hair, groom, hair_bvh, nullptr, &skin, &skin_bvh, o);
    EXPECT_GT(g1.traced, 0u);
    EXPECT_EQ(g1.rays, g3.rays);
    EXPECT_TRUE(same_bits(g1.omega, g3.omega));
    EXPECT_FALSE(same_bits(g1.omega, c1.omega)); // the grid's depths, not the column's
}

} // namespace
} // namespace fg::test
