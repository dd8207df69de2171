// The skin fit's fast path (prep/skin_clearance.h): the proof that a strand on its skin needs no
// point lifted never holds for a strand that the exact fit changes (a point under the skin, or
// beside a crease), and holds for the plain cases it exists for, on meshes with exact and with
// tilted shading normals.
#include "bvh/closest_point.h"
#include "prep/skin_clearance.h"
#include "prep/skin_fit.h"
#include "prep_test_util.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"
#include "scene/stable_random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fg::test {
namespace {

using namespace fg::scene;

struct Verdict {
    bool cleared = false;
    SkinFit exact; // the fit without the fast path
};

// `pts` with points[0] on the skin; the proof's answer and the exact fit's.
Verdict judge(const Skinned& skin, const SkinPlanes& planes, const std::vector<glm::dvec3>& pts) {
    const bvh::SurfacePoint root = bvh::closest_point(skin.bvh, skin.mesh, glm::vec3(pts[0]));
    Verdict v;
    v.cleared = strand_clears_skin(pts, root.triangle, skin.mesh, skin.bvh, planes);
    std::vector<glm::dvec3> copy = pts;
    const std::vector<float> radii(pts.size(), 0.01f);
    v.exact = fit_strand_to_skin(copy, radii, root, skin.mesh, skin.bvh);
    return v;
}

TEST(SkinClearance, NeverClearsAStrandWithAPointUnderThePlane) {
    const Skinned plane(make_plane({0, 0, 0}, {10, 10}, 4));
    const SkinPlanes planes = skin_planes(plane.mesh, plane.bvh);
    // Rising: cleared. Dipping under by 0.2, by one ulp-scale amount, or ending under: never.
    const Verdict up = judge(plane, planes, {{0.5, 0, 0.5}, {0.6, 0.3, 0.5}, {0.8, 0.6, 0.4}});
    EXPECT_TRUE(up.cleared);
    EXPECT_EQ(up.exact.lifted, 0u);
    for (const double dip : {-0.2, -1e-3, -1e-5}) {
        const Verdict d = judge(plane, planes, {{0.5, 0, 0.5}, {1, dip, 0.5}, {1.5, 0.4, 0.5}});
        EXPECT_FALSE(d.cleared) << dip;
        EXPECT_EQ(d.exact.lifted, 1u) << dip;
    }
    const Verdict end = judge(plane, planes, {{0.5, 0, 0.5}, {1, 0.2, 0.5}, {1.5, -0.1, 0.5}});
    EXPECT_FALSE(end.cleared);
    // Lying in the plane: nothing to lift, but too near the skin for the proof (it needs 256 ulps
    // of height against the rounding of the closest point): the exact path.
    const Verdict flat = judge(plane, planes, {{-2, 0, 0}, {-1, 0, 0}});
    EXPECT_EQ(flat.exact.lifted, 0u);
    EXPECT_FALSE(flat.cleared);
}

TEST(SkinClearance, NeverClearsAPointBesideTheBorderOfTiltedNormals) {
    // A plane whose shading normals lean 40 degrees toward -x; a strand rooted near its border
    // (x = 5) whose next point is beyond the border, a little above the plane: the way from its
    // closest point (on the border) points along +x, 130 degrees from the shading normal, so the
    // fit lifts it, though it is above the plane. The lemma holds there only for points high
    // enough for the tilt (h / r >= cos(110 - 40 degrees)).
    Mesh m = make_plane({0, 0, 0}, {10, 10}, 4);
    const float a = glm::radians(40.0f);
    for (glm::vec3& n : m.normals) n = glm::vec3(-std::sin(a), std::cos(a), 0);
    const Skinned plane(std::move(m));
    const SkinPlanes planes = skin_planes(plane.mesh, plane.bvh);
    const Verdict beside = judge(plane, planes, {{4.5, 0, 0}, {5.5, 0.05, 0}, {5.6, 0.5, 0}});
    EXPECT_EQ(beside.exact.lifted, 1u);
    EXPECT_FALSE(beside.cleared);
    // Rising straight up from the root: h / r = 1, cleared.
    const Verdict up = judge(plane, planes, {{0.5, 0, 0.5}, {0.5, 0.3, 0.5}, {0.5, 0.6, 0.5}});
    EXPECT_EQ(up.exact.lifted, 0u);
    EXPECT_TRUE(up.cleared);
}

TEST(SkinClearance, AStrandOffItsSkinIsMovedThenProved) {
    // Rooted above the plane: moved down onto it, then cleared (its points stay above), or, with
    // a point that the move takes under the plane, lifted by the exact path: the same answers as
    // the fit without the proof.
    const Skinned plane(make_plane({0, 0, 0}, {10, 10}, 4));
    const SkinPlanes planes = skin_planes(plane.mesh, plane.bvh);
    const std::vector<float> radii(3, 0.01f);
    for (const double low : {0.6, 0.1}) {
        const std::vector<glm::dvec3> in = {{1, 0.3, 1}, {1, low, 1}, {1.2, 0.9, 1}};
        const bvh::SurfacePoint root = bvh::closest_point(plane.bvh, plane.mesh, glm::vec3(in[0]));
        std::vector<glm::dvec3> fast = in, exact = in;
        const SkinFit f = fit_strand_to_skin(fast, radii, root, plane.mesh, plane.bvh, &planes);
        const SkinFit e = fit_strand_to_skin(exact, radii, root, plane.mesh, plane.bvh);
        EXPECT_TRUE(f.moved);
        EXPECT_EQ(f.cleared, low > 0.3) << low;
        EXPECT_EQ(f.lifted, e.lifted) << low;
        EXPECT_EQ(e.lifted, low > 0.3 ? 0u : 1u) << low;
        EXPECT_EQ(fast, exact) << low;
    }
}

// Random strands rooted on a sphere (points from random walks that often go under the skin), with
// the mesh's exact normals and with its vertex normals tilted at random: whenever the proof
// holds, the exact fit lifts nothing; and both answers occur. The nodes' cones (NodeCone) only
// shorten the proof: without them it gives the same answer for every strand.
// outward: the side the strands grow to (-1 for a skin facing its inside).
void check_random_strands(const Skinned& skin, uint64_t seed, std::size_t min_cleared, double outward = 1.0) {
    const SkinPlanes planes = skin_planes(skin.mesh, skin.bvh);
    SkinPlanes triangles_only = planes;
    triangles_only.nodes.clear();
    std::size_t usable = 0;
    for (const NodeCone& c : planes.nodes) usable += c.usable ? 1 : 0;
    EXPECT_GT(usable, planes.nodes.size() / 4);
    std::size_t cleared = 0, lifted = 0;
    for (uint64_t s = 0; s < 3000; ++s) {
        auto u = [&](uint64_t k) { return 2 * unit_double(hash3(seed, s, k)) - 1; };
        const glm::dvec3 dir = glm::normalize(glm::dvec3(u(0), u(1), u(2)) + glm::dvec3(0, 0, 1e-3));
        const bvh::SurfacePoint on = bvh::closest_point(skin.bvh, skin.mesh, glm::vec3(1.5 * dir));
        std::vector<glm::dvec3> pts = {glm::dvec3(on.position)};
        // Steps along the outward direction (most strands), or random (some dive under).
        const double out = s % 3 == 0 ? 0.0 : 0.05 * outward;
        const double step = s % 5 == 0 ? 0.002 : 0.03;
        for (uint64_t i = 1; i < 8; ++i)
            pts.push_back(glm::dvec3(glm::vec3(
                pts.back() + out * dir + step * glm::dvec3(u(3 * i + 3), u(3 * i + 4), u(3 * i + 5)))));
        const Verdict v = judge(skin, planes, pts);
        const bvh::SurfacePoint root = bvh::closest_point(skin.bvh, skin.mesh, glm::vec3(pts[0]));
        EXPECT_EQ(strand_clears_skin(pts, root.triangle, skin.mesh, skin.bvh, triangles_only), v.cleared)
            << "strand " << s << ": the cones change the proof's answer";
        if (v.exact.moved) continue; // a root not on the skin within the tolerance: not the case here
        if (v.cleared) {
            ++cleared;
            EXPECT_EQ(v.exact.lifted, 0u) << "strand " << s << ": cleared, but the fit lifts a point";
        }
        lifted += v.exact.lifted > 0;
    }
    EXPECT_GT(cleared, min_cleared);
    EXPECT_GT(lifted, 300u);
}

TEST(SkinClearance, RandomStrandsOnASphereAreClearedOnlyWhenNothingIsLifted) {
    check_random_strands(Skinned(make_sphere({0.5f, -1, 2}, 1.5f, 3)), 1, 1000);
}

TEST(SkinClearance, RandomStrandsOnASphereWithTiltedNormals) {
    // Vertex normals tilted at random: triangles on which the lemma holds at any height, only
    // high enough above them, and never.
    Mesh m = make_sphere({0.5f, -1, 2}, 1.5f, 3);
    for (std::size_t i = 0; i < m.normals.size(); ++i) {
        auto u = [&](uint64_t k) { return 2 * unit_double(hash3(7, i, k)) - 1; };
        const float amount = i % 7 == 0 ? 3.0f : 0.4f; // every 7th vertex's normal anywhere
        m.normals[i] = glm::normalize(m.normals[i] + amount * glm::vec3(float(u(0)), float(u(1)), float(u(2))));
    }
    const Skinned skin(std::move(m));
    const SkinPlanes planes = skin_planes(skin.mesh, skin.bvh);
    std::size_t classes[3] = {0, 0, 0};
    for (const SkinPlane& p : planes.planes)
        ++classes[p.least_ratio == 0 ? 0 : p.least_ratio > 1 ? 2 : 1];
    EXPECT_GT(classes[0], 0u);
    EXPECT_GT(classes[1], 0u);
    EXPECT_GT(classes[2], 0u);
    check_random_strands(skin, 2, 200);
}

// The inside of a sphere as the skin (its normals inward): every node's box centre lies above its
// triangles' planes (a negative reach), where a cone's bound must not wrap past 180 degrees.
TEST(SkinClearance, RandomStrandsInsideASphere) {
    Mesh m = make_sphere({0.5f, -1, 2}, 1.5f, 3);
    for (glm::vec3& n : m.normals) n = -n;
    check_random_strands(Skinned(std::move(m)), 3, 300, -1.0);
}

// A trough: a floor with two walls leaning out at 45 degrees, flat-shaded. Over the whole
// trough the normals spread 45 degrees about +z and the box's centre lies half a unit above the
// floor; a point just under the floor is below it all the same, and never cleared.
TEST(SkinClearance, NeverClearsAPointUnderATroughsFloor) {
    Mesh m;
    auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        const uint32_t first = uint32_t(m.positions.size());
        for (const glm::vec3& p : {a, b, c, d}) m.positions.push_back(p), m.normals.push_back(n);
        m.triangles.emplace_back(first, first + 1, first + 2);
        m.triangles.emplace_back(first, first + 2, first + 3);
    };
    quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});  // the floor, normal +z
    quad({-1, 1, 0}, {1, 1, 0}, {1, 2, 1}, {-1, 2, 1});    // normal (0, -1, 1) / sqrt 2
    quad({-1, -2, 1}, {1, -2, 1}, {1, -1, 0}, {-1, -1, 0}); // normal (0, 1, 1) / sqrt 2
    const Skinned trough(std::move(m));
    const SkinPlanes planes = skin_planes(trough.mesh, trough.bvh);
    ASSERT_TRUE(planes.nodes[0].usable);
    EXPECT_LT(planes.nodes[0].reach, 0.0);
    const Verdict under = judge(trough, planes, {{0.3, 0.2, 0}, {0, 0, -0.1}});
    EXPECT_EQ(under.exact.lifted, 1u);
    EXPECT_FALSE(under.cleared);
    const Verdict over = judge(trough, planes, {{0.3, 0.2, 0}, {0, 0, 0.1}, {0.1, 0, 0.3}});
    EXPECT_EQ(over.exact.lifted, 0u);
    EXPECT_TRUE(over.cleared);
}

TEST(SkinClearance, TheFurballOnItsSphereIsClearedAndUnchanged) {
    // A procedural groom on a sphere, as the default scene: every strand cleared, to the bit.
    const Skinned sphere(make_sphere({0.5f, -1, 2}, 1.5f, 4));
    const Groom grown = grow_groom(sphere.mesh, curly_fur(400));
    const PreparedHair h = sphere.prepare(grown);
    EXPECT_EQ(h.stats.strands_cleared, grown.strand_count());
    EXPECT_EQ(h.stats.points_lifted, 0u);
    EXPECT_EQ(h.hair.points, grown.points);
}

} // namespace
} // namespace fg::test
