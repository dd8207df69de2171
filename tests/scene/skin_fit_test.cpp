// Strands put on their skin (prep/skin_fit.h) with known answers: a strand rooted under or
// above a plane or a sphere ends up rooted on it with its shape kept, points under the skin
// are lifted to rest on it, and strands already on the skin come out unchanged to the bit.
#include "bvh/closest_point.h"
#include "bvh/triangle_bvh.h"
#include "prep/strand_prep.h"
#include "prep_test_util.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fg::test {
namespace {

using namespace fg::scene;

std::vector<glm::vec3> strand(const PreparedHair& h, std::size_t s) {
    return {h.hair.points.begin() + h.hair.strand_offsets[s], h.hair.points.begin() + h.hair.strand_offsets[s + 1]};
}

TEST(SkinFit, AStrandRootedUnderOrAboveAPlaneIsTranslatedOntoIt) {
    // Plane y = 0 facing +y. Strand 0 rooted 0.5 under it, strand 1 0.3 above, both rising.
    const Skinned skin(make_plane({0, 0, 0}, {10, 10}, 4));
    const std::vector<glm::vec3> under = {{1, -0.5f, 1}, {1.2f, 0.1f, 1}, {1.5f, 0.6f, 1.1f}};
    const std::vector<glm::vec3> above = {{-2, 0.3f, 0.5f}, {-2, 0.8f, 0.7f}, {-1.8f, 1.2f, 0.9f}};
    const PreparedHair h = skin.prepare(groom_of({under, above}));
    EXPECT_EQ(h.stats.roots_moved, 2u);
    EXPECT_EQ(h.stats.points_lifted, 0u);
    EXPECT_NEAR(h.stats.max_root_distance, 0.5, 1e-6); // as authored
    const glm::vec3 shift[2] = {{0, 0.5f, 0}, {0, -0.3f, 0}};
    const std::vector<glm::vec3>* in[2] = {&under, &above};
    for (std::size_t s = 0; s < 2; ++s) {
        const std::vector<glm::vec3> out = strand(h, s);
        ASSERT_EQ(out.size(), 3u);
        EXPECT_EQ(out[0].y, 0.0f) << "strand " << s; // the root on the plane exactly
        for (std::size_t i = 0; i < 3; ++i) // the shape kept: every point moved by the root's shift
            EXPECT_LT(glm::length(out[i] - ((*in[s])[i] + shift[s])), 1e-6f) << "strand " << s << " point " << i;
        EXPECT_NEAR(h.heights[h.hair.strand_offsets[s]], 0.0f, 1e-6f);
    }
}

TEST(SkinFit, AStrandRootedUnderASphereEndsOnItWithItsShape) {
    // Icosphere of radius 2 at c; the strand's root 0.25 under the surface along the radius,
    // the strand tilted away from the normal. Its root ends on the mesh (closest-point distance
    // zero up to float rounding), every point moved by one vector (the shape kept), and that
    // vector points out of the sphere along its normal there (within the facet's tilt).
    const glm::vec3 c(0.5f, -1, 2);
    const Skinned skin(make_sphere(c, 2, 4));
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f));
    const glm::vec3 t = glm::normalize(glm::cross(n, glm::vec3(1, 0, 0)));
    std::vector<glm::vec3> s;
    for (int i = 0; i < 5; ++i) s.push_back(c + (1.75f + 0.2f * float(i)) * n + 0.15f * float(i) * t);
    const PreparedHair h = skin.prepare(groom_of({s}));
    EXPECT_EQ(h.stats.roots_moved, 1u);
    EXPECT_EQ(h.stats.points_lifted, 0u);
    const std::vector<glm::vec3> out = strand(h, 0);
    const bvh::SurfacePoint sp = bvh::closest_point(skin.bvh, skin.mesh, out[0]);
    EXPECT_LT(sp.distance, 1e-6f);
    const glm::vec3 moved = out[0] - s[0];
    for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LT(glm::length((out[i] - s[i]) - moved), 2e-6f) << i;
    // The facets of a 4-times subdivided icosphere lie within 0.3% of the radius of the sphere.
    EXPECT_NEAR(glm::length(moved), 0.25f, 0.006f);
    EXPECT_GT(glm::dot(glm::normalize(moved), n), 0.999f);
}

TEST(SkinFit, PointsUnderTheSkinAreLiftedOntoItAndOthersKept) {
    const Skinned skin(make_plane({0, 0, 0}, {10, 10}, 4));
    // Rooted on the plane; its second point dips 0.2 under it; the third is above.
    const std::vector<glm::vec3> dip = {{0.5f, 0, 0.5f}, {1, -0.2f, 0.5f}, {1.5f, 0.4f, 0.5f}};
    // Rooted on the plane near its border (x = 5); its tip hangs below the plane's level but
    // beside the mesh, not under it (the closest point is on the border): kept.
    const std::vector<glm::vec3> beside = {{4.5f, 0, 0}, {5.5f, 0.2f, 0}, {8, -0.5f, 0}};
    const PreparedHair h = skin.prepare(groom_of({dip, beside}));
    EXPECT_EQ(h.stats.roots_moved, 0u);
    EXPECT_EQ(h.stats.points_lifted, 1u);
    const std::vector<glm::vec3> a = strand(h, 0), b = strand(h, 1);
    EXPECT_EQ(a[0], dip[0]);
    // Resting on the skin: one radius (0.01) above the closest skin point, along its normal.
    EXPECT_LT(glm::length(a[1] - glm::vec3(1, 0.01f, 0.5f)), 1e-6f);
    EXPECT_EQ(a[2], dip[2]);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(b[i], beside[i]) << i;
    // A strand growing straight into the skin: its second point rests above its root.
    const std::vector<glm::vec3> into = {{-1, 0, -1}, {-1, -0.3f, -1}, {-0.5f, 0.5f, -1}};
    const PreparedHair k = skin.prepare(groom_of({into}));
    EXPECT_EQ(k.stats.points_lifted, 1u);
    EXPECT_LT(glm::length(strand(k, 0)[1] - glm::vec3(-1, 0.01f, -1)), 1e-6f);
    for (const glm::vec3& t : k.tangents) {
        EXPECT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
    }
}

TEST(SkinFit, StrandsOnTheSkinAndUnfittedGroomsAreUnchangedToTheBit) {
    // Upright and lying strands rooted on a plane, and a procedural groom on a sphere (roots
    // on the mesh, strands along the normals): nothing moves.
    const Skinned plane(make_plane({0, 0, 0}, {10, 10}, 4));
    const Groom flat = groom_of({{{0, 0, 0}, {0, 0.5f, 0}, {0, 1, 0}},
                                 {{-2, 0, 0}, {-1, 0, 0}},
                                 {{3, 0, -3}, {3.2f, 0.3f, -3}, {3.5f, 0.4f, -3}, {3.9f, 0.2f, -3}}});
    const PreparedHair a = plane.prepare(flat);
    EXPECT_EQ(a.stats.roots_moved, 0u);
    EXPECT_EQ(a.stats.points_lifted, 0u);
    EXPECT_EQ(a.hair.points, flat.points);

    const Skinned sphere(make_sphere({0.5f, -1, 2}, 1.5f, 4));
    const Groom grown = grow_groom(sphere.mesh, curly_fur(500));
    const PreparedHair b = sphere.prepare(grown);
    EXPECT_EQ(b.stats.roots_moved, 0u);
    EXPECT_EQ(b.stats.points_lifted, 0u);
    EXPECT_EQ(b.hair.points, grown.points);

    // fit_to_skin false: the raw data, even under the skin.
    const Groom under = groom_of({{{1, -0.5f, 1}, {1, -0.2f, 1}, {1, 0.6f, 1}}});
    const PreparedHair c = plane.prepare(under, false);
    EXPECT_EQ(c.stats.roots_moved, 0u);
    EXPECT_EQ(c.stats.points_lifted, 0u);
    EXPECT_EQ(c.hair.points, under.points);
    EXPECT_NEAR(c.stats.max_root_distance, 0.5, 1e-6);
}

} // namespace
} // namespace fg::test
