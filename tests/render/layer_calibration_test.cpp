// The auto layer's calibration (render/layer_calibration.h) on a groom whose paths leave it
// through its side: a narrow strip of dense strands (as the mohawk's crest), W = 0.1 wide and
// 4 long on a flat skin (z = 0, no skin mesh), straight strands of height 1 tilted 20 degrees
// along the strip, 8000 roots per unit area of diameter 0.0025 (column depth n_A d L = 21; the
// bake's median 16, its neighbourhoods reaching past the strip's edges; the mohawk with
// children's is 20). The slab the layer assumes is unbounded, so a grazing ray's depth
// there is about 16 sin a / |mu| (over 60 for |mu| < 0.25), while the traced ray crosses at most the
// strip's width (depth about 2 across it) and mostly gets out. Omega must then go far below
// 1/16 for the layer to match. The check: in every bin the calibration decides, the layer's
// mean exp(-Omega tau) over the bin's rays equals their traced mean visibility (the property
// Omega is solved for) within 0.005; deterministic (seeded), the solver's bisection is exact to
// far better. With Omega bounded below by 1/16 (as before) 10 of the 32 bins sat at the bound,
// their layer at 0.015-0.27 against a traced 0.33-0.36.
#include "bvh/segment_bvh.h"
#include "render/layer_calibration.h"
#include "render/occlusion_density.h"
#include "render/occlusion_grid.h"
#include "render/scene_upload.h"
#include "render_layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace fg::test {
namespace {

render::HairArrays strip_groom() {
    constexpr double kWidth = 0.1, kLength = 4.0, kDensity = 8000.0, kTilt = 20.0;
    constexpr float kRadius = 0.00125f;
    constexpr uint32_t kPoints = 4;
    render::HairArrays hair;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(-0.5 * kWidth, 0.5 * kWidth), uy(-0.5 * kLength, 0.5 * kLength);
    const double th = kTilt * std::numbers::pi / 180.0;
    const glm::dvec3 t(0.0, std::sin(th), std::cos(th));
    const uint32_t n = uint32_t(kDensity * kWidth * kLength);
    for (uint32_t s = 0; s < n; ++s) {
        const glm::dvec3 root(ux(rng), uy(rng), 0.0);
        const uint32_t first = uint32_t(hair.points.size());
        hair.strand_offsets.push_back(first);
        for (uint32_t i = 0; i < kPoints; ++i) {
            const double h = double(i) / double(kPoints - 1);
            hair.points.emplace_back(glm::vec3(root + t * (h / t.z)), kRadius);
            hair.tangents.emplace_back(glm::vec3(t), float(h));
            hair.frames.emplace_back(1.0f, 0.0f, 0.0f, float(h));
            hair.point_strand.push_back(s);
        }
        hair.strands.emplace_back(first, kPoints, s, 0u);
        hair.strand_normals.emplace_back(0.0f, 0.0f, 1.0f, float(1.0 / t.z));
    }
    hair.strand_offsets.push_back(uint32_t(hair.points.size()));
    return hair;
}

// Prints the calibration's table (Omega, traced, layer, rays per bin) and calls check(k, j, b)
// for each bin its rays decided; returns how many did.
template <class F> uint32_t each_decided_bin(const render::LayerCalibration& cal, F&& check) {
    uint32_t decided = 0;
    for (uint32_t k = 0; k < gpu::kCalibrationHeights; ++k) {
        for (uint32_t j = 0; j < gpu::kCalibrationCosines; ++j) {
            const uint32_t b = k * gpu::kCalibrationCosines + j;
            std::printf(" %6.4f %.3f %.3f (%4u)", cal.omega[b], cal.traced_visible[b], cal.layer_visible[b],
                        cal.rays[b]);
            if (cal.rays[b] == 0) continue;
            ++decided;
            check(k, j, b);
        }
        std::printf("\n");
    }
    return decided;
}

TEST(LayerCalibration, LayerMatchesTracedVisibilityInEveryBinOfANarrowDenseStrip) {
    const render::HairArrays hair = strip_groom();
    const render::OcclusionDensity density = render::bake_occlusion_density(hair, nullptr);
    const scene::Groom groom = render::groom_of(hair);
    const bvh::Bvh bvh = bvh::build_segment_bvh(groom);
    const render::LayerCalibration cal = render::calibrate_layer(hair, groom, bvh, density, nullptr, nullptr);
    std::printf("strip: l d per unit area %.2f (median column); per bin: Omega, traced, layer (rays)\n",
                density.median_depth);
    EXPECT_GT(density.median_depth, 15.0);
    uint32_t below = 0;
    const uint32_t decided = each_decided_bin(cal, [&](uint32_t k, uint32_t j, uint32_t b) {
        below += cal.omega[b] < 1.0f / 16.0f ? 1 : 0;
        EXPECT_NEAR(cal.layer_visible[b], cal.traced_visible[b], 0.005) << "height bin " << k << " mu bin " << j;
    });
    EXPECT_GE(decided, 24u);  // most bins have their 200 rays
    EXPECT_GE(below, 2u);     // the strip needs Omega under 1/16 somewhere (else the test shows nothing)
}

// The grid layer on the same strip: its march leaves the strip through the side as the traced
// rays do, so its calibration needs no such correction. In every decided bin Omega stays
// within [1/3, 3] (the column's went under 1/16), and the layer matches the traced mean there
// as above.
TEST(LayerCalibration, TheGridFollowsTheStripsSidesWithoutALargeCorrection) {
    const render::HairArrays hair = strip_groom();
    const render::OcclusionGrid grid = render::bake_occlusion_grid(hair, nullptr, 1.0f);
    ASSERT_FALSE(grid.empty());
    const scene::Groom groom = render::groom_of(hair);
    const bvh::Bvh bvh = bvh::build_segment_bvh(groom);
    const render::LayerCalibration cal = render::calibrate_layer(hair, groom, bvh, grid, nullptr, nullptr);
    std::printf("strip, grid layer (voxel %.4f): per bin Omega, traced, layer (rays)\n", grid.voxel);
    const uint32_t decided = each_decided_bin(cal, [&](uint32_t k, uint32_t j, uint32_t b) {
        EXPECT_GT(cal.omega[b], 1.0f / 3.0f) << "height bin " << k << " mu bin " << j;
        EXPECT_LT(cal.omega[b], 3.0f) << "height bin " << k << " mu bin " << j;
        EXPECT_NEAR(cal.layer_visible[b], cal.traced_visible[b], 0.005) << "height bin " << k << " mu bin " << j;
    });
    EXPECT_GE(decided, 24u);
}

// The renderer calibrates against a tree over runs of segments (kCalibrationSegmentsPerBox,
// bvh/segment_bvh.h) where the device traces no hair: on the strip, whose rays cross dense
// hair from every side, the same table and the same traced means as with the plain tree.
TEST(LayerCalibration, TheTreeOverRunsOfSegmentsGivesTheSameTable) {
    const render::HairArrays hair = strip_groom();
    const render::OcclusionGrid grid = render::bake_occlusion_grid(hair, nullptr, 1.0f);
    const scene::Groom groom = render::groom_of(hair);
    const bvh::Bvh plain = bvh::build_segment_bvh(groom);
    const bvh::Bvh runs = bvh::build_segment_bvh(groom, bvh::segment_build_options(), render::kCalibrationSegmentsPerBox);
    ASSERT_NE(runs.prims, plain.prims); // a different tree
    const render::LayerCalibration a = render::calibrate_layer(hair, groom, plain, grid, nullptr, nullptr);
    const render::LayerCalibration b = render::calibrate_layer(hair, groom, runs, grid, nullptr, nullptr);
    EXPECT_EQ(a.omega, b.omega);
    EXPECT_EQ(a.rays, b.rays);
    EXPECT_EQ(a.traced_visible, b.traced_visible);
    EXPECT_GT(a.traced, 0u);
    EXPECT_EQ(a.traced, b.traced);
}

} // namespace
} // namespace fg::test
