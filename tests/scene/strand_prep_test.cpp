// Strand preprocessing: occlusion heights against analytic ones on a flat skin, N_O against
// the sphere's normal, continuous frames, and refinement that keeps the ends and the length.
#include "bvh/triangle_bvh.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"
#include "scene/stable_random.h"
#include "prep/strand_prep.h"
#include "prep_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fg::test {
namespace {

using namespace fg::scene;

PrepOptions no_refinement() {
    PrepOptions o;
    o.min_points = 2;
    return o;
}

TEST(StrandPrep, OcclusionHeightsOnAFlatSkinAreTheAnalyticOnes) {
    // Plane y = 0 (normal +y). Strands: upright, tilted 60 degrees from the normal, lying flat,
    // and a curve; h_O = y / thickness exactly.
    const Skinned skin(make_plane({0, 0, 0}, {10, 10}, 4));
    const float c = std::cos(std::numbers::pi_v<float> / 3), s = std::sin(std::numbers::pi_v<float> / 3);
    const Groom g = groom_of({{{0, 0, 0}, {0, 0.5f, 0}, {0, 1, 0}},
                              {{1, 0, 1}, {1 + s, c, 1}, {1 + 2 * s, 2 * c, 1}},
                              {{-2, 0, 0}, {-1, 0, 0}},
                              {{3, 0, -3}, {3.2f, 0.3f, -3}, {3.5f, 0.4f, -3}, {3.9f, 0.2f, -3}}});
    Occlusion occ;
    occ.thickness = 0.8f;
    const HairInput in = skin.input(g);
    const PreparedHair h = prepare_hair(std::span(&in, 1), occ, no_refinement());
    ASSERT_EQ(h.heights.size(), g.points.size());
    EXPECT_FALSE(h.thickness_derived);
    EXPECT_EQ(h.layer_thickness, 0.8f);
    for (std::size_t i = 0; i < g.points.size(); ++i)
        EXPECT_NEAR(h.heights[i], g.points[i].y / 0.8f, 1e-6f) << "point " << i; // float rounding
    for (const glm::vec3 n : h.occlusion_normals) EXPECT_NEAR(glm::dot(n, glm::vec3(0, 1, 0)), 1.0f, 1e-6f);
    EXPECT_EQ(h.stats.roots_on_skin, 4u);
    EXPECT_NEAR(h.stats.max_root_distance, 0.0, 1e-6);
}

TEST(StrandPrep, DerivedThicknessIsThe95thPercentileOfStrandHeights) {
    const Skinned skin(make_plane({0, 0, 0}, {200, 200}, 8));
    std::vector<std::vector<glm::vec3>> strands;
    for (int i = 1; i <= 101; ++i) // heights 0.01 .. 1.01, one of each
        strands.push_back({{float(i), 0, 0}, {float(i), 0.01f * float(i), 0}});
    const Groom g = groom_of(strands);
    const HairInput in = skin.input(g);
    const PreparedHair h = prepare_hair(std::span(&in, 1), Occlusion{}, no_refinement());
    EXPECT_TRUE(h.thickness_derived);
    // 101 values, the 95th percentile is the 96th smallest (index 0.95 x 100 = 95): 0.96.
    EXPECT_NEAR(h.layer_thickness, 0.96f, 1e-6f);
    EXPECT_NEAR(h.heights[2 * 100 + 1], 1.01f / 0.96f, 1e-5f);
}

TEST(StrandPrep, OcclusionNormalIsTheSphereNormalAtTheRoot) {
    const Skinned skin(make_sphere({0.5f, -1, 2}, 1.5f, 4));
    GrowParams p = curly_fur(400); // the root tangent is not the normal
    p.gravity = 0.8f;
    const Groom g = grow_groom(skin.mesh, p);
    const HairInput in = skin.input(g, 99);
    const PreparedHair h = prepare_hair(std::span(&in, 1), Occlusion{}, no_refinement());
    ASSERT_EQ(h.occlusion_normals.size(), 400u);
    double worst = 0;
    for (std::size_t s = 0; s < 400; ++s) {
        const glm::vec3 root = g.points[g.strand_offsets[s]];
        const glm::vec3 normal = glm::normalize(root - glm::vec3(0.5f, -1, 2));
        worst = std::max(worst, double(glm::length(h.occlusion_normals[s] - normal)));
        EXPECT_EQ(h.seeds[s], strand_seed(99, s));
    }
    // The interpolated vertex normal at a point of a sphere's flat face points exactly along
    // the point's radius (n_i = (p_i - c) / r); float rounding of roots and normals: 1e-5.
    EXPECT_LT(worst, 1e-5);
    EXPECT_NE(h.seeds[0], h.seeds[1]);

    // Overrides.
    Occlusion fixed;
    fixed.normal = OcclusionNormal::Fixed;
    fixed.fixed_normal = {0, 0, 1};
    const PreparedHair f = prepare_hair(std::span(&in, 1), fixed, no_refinement());
    EXPECT_EQ(f.occlusion_normals[7], glm::vec3(0, 0, 1));
    Occlusion tangent;
    tangent.normal = OcclusionNormal::RootTangent;
    const PreparedHair t = prepare_hair(std::span(&in, 1), tangent, no_refinement());
    const uint32_t a = g.strand_offsets[7];
    EXPECT_LT(glm::length(t.occlusion_normals[7] - glm::normalize(g.points[a + 1] - g.points[a])), 1e-6f);
}

TEST(StrandPrep, FramesAreOrthonormalContinuousAndStartAtTheSkinTangent) {
    // A helix standing straight up from a plane, and a strand exactly along N_O: the case where
    // cross(T, up) would be undefined.
    const Skinned skin(make_plane({0, 0, 0}, {4, 4}, 2));
    std::vector<glm::vec3> helix, upright;
    for (int i = 0; i < 64; ++i) {
        const float a = 0.2f * float(i);
        helix.push_back({0.3f * (std::cos(a) - 1), 0.05f * float(i), 0.3f * std::sin(a)});
        upright.push_back({1, 0.1f * float(i), 1});
    }
    const Groom g = groom_of({helix, upright});
    const HairInput in = skin.input(g);
    const PreparedHair h = prepare_hair(std::span(&in, 1), Occlusion{}, no_refinement());
    for (std::size_t s = 0; s < 2; ++s) {
        const uint32_t a = h.hair.strand_offsets[s], b = h.hair.strand_offsets[s + 1];
        // The first x is the skin's tangent made perpendicular to T: it lies in the plane's
        // tangent directions as far as T allows, so here (T = +y for the upright strand) it
        // is horizontal.
        if (s == 1) {
            EXPECT_NEAR(h.frame_x[a].y, 0.0f, 1e-6f);
        }
        for (uint32_t i = a; i < b; ++i) {
            EXPECT_NEAR(glm::length(h.tangents[i]), 1.0f, 1e-5f);
            EXPECT_NEAR(glm::length(h.frame_x[i]), 1.0f, 1e-5f);
            EXPECT_NEAR(glm::dot(h.tangents[i], h.frame_x[i]), 0.0f, 1e-5f);
            if (i > a) {
                // Rotation-minimizing: x turns no more than the tangent does between points
                // (plus float rounding).
                const float turn_t = std::acos(std::min(1.0f, glm::dot(h.tangents[i], h.tangents[i - 1])));
                const float turn_x = std::acos(std::min(1.0f, glm::dot(h.frame_x[i], h.frame_x[i - 1])));
                EXPECT_LE(turn_x, turn_t + 2e-3f) << "strand " << s << " point " << i;
            }
        }
        EXPECT_FLOAT_EQ(h.arc[a], 0.0f);
        EXPECT_FLOAT_EQ(h.arc[b - 1], 1.0f);
    }
    // The upright strand's frames never turn.
    const uint32_t a = h.hair.strand_offsets[1];
    EXPECT_LT(glm::length(h.frame_x[a] - h.frame_x[a + 63]), 1e-6f);
}

TEST(StrandPrep, RefinementKeepsTheEndsTheKnotsAndTheLength) {
    // 4 points on a quarter circle of radius 1 (the bear's case: few points on a curved strand).
    std::vector<glm::vec3> arc;
    for (int i = 0; i < 4; ++i) {
        const float a = std::numbers::pi_v<float> / 2 * float(i) / 3;
        arc.push_back({std::cos(a), std::sin(a), 0});
    }
    const Groom g = groom_of({arc, {{5, 0, 0}, {5, 1, 0}}});
    HairInput in{&g, nullptr, nullptr, 1};
    PrepOptions o;
    o.min_points = 8;
    const PreparedHair h = prepare_hair(std::span(&in, 1), Occlusion{}, o);
    // ceil(7 / 3) = 3 pieces per segment: 10 points; the straight 2-point strand: 7 pieces.
    ASSERT_EQ(h.hair.point_count(0), 10u);
    ASSERT_EQ(h.hair.point_count(1), 8u);
    EXPECT_EQ(h.stats.refined_strands, 2u);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(h.hair.points[3 * k], arc[k]) << "knot " << k;
    double poly = 0;
    for (int i = 1; i < 4; ++i) poly += glm::length(glm::dvec3(arc[i]) - glm::dvec3(arc[i - 1]));
    const double exact = std::numbers::pi / 2;
    // The polyline through the 4 points is 1.14% short of the arc; the refined one must be
    // closer and within 0.5% (centripetal Catmull-Rom with parabolic end phantoms: 0.31%).
    EXPECT_GT(h.lengths[0], poly);
    EXPECT_NEAR(h.lengths[0], exact, 0.005 * exact);
    for (uint32_t i = 0; i < 10; ++i) EXPECT_NEAR(glm::length(h.hair.points[i]), 1.0f, 0.006f);
    // The straight strand stays straight, ends exact, length exact.
    EXPECT_EQ(h.hair.points[10], glm::vec3(5, 0, 0));
    EXPECT_EQ(h.hair.points[17], glm::vec3(5, 1, 0));
    EXPECT_NEAR(h.lengths[1], 1.0f, 1e-6f);
    for (uint32_t i = 10; i < 18; ++i) EXPECT_EQ(h.hair.points[i].x, 5.0f);
    // Without a skin, N_O is the root tangent.
    EXPECT_LT(glm::length(h.occlusion_normals[1] - glm::vec3(0, 1, 0)), 1e-6f);
    EXPECT_EQ(h.stats.roots_on_skin, 0u);
}

TEST(StrandPrep, SceneGroomsConcatenateWithTheirOwnSeeds) {
    Scene s;
    s.skins.push_back({});
    s.meshes.push_back(make_sphere({0, 0, 0}, 1, 2));
    GroomSpec a, b;
    a.kind = b.kind = GroomKind::Procedural;
    a.skin = b.skin = 0;
    a.seed = 3;
    b.seed = 4;
    s.grooms = {a, b};
    GrowParams p;
    p.count = 10;
    p.length = 0.1f;
    s.groom_data = {grow_groom(s.meshes[0], p), grow_groom(s.meshes[0], p)};
    s.assets_loaded = true;
    const PreparedHair h = prepare_hair(s);
    ASSERT_EQ(h.stats.strands, 20u);
    EXPECT_EQ(h.groom_of_strand[9], 0u);
    EXPECT_EQ(h.groom_of_strand[10], 1u);
    EXPECT_EQ(h.seeds[10], strand_seed(4, 0));
    EXPECT_EQ(h.hair.strand_offsets[10], 10u * 16u); // default 16 points per strand, no refinement
}

} // namespace
} // namespace fg::test
