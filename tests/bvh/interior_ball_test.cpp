// The ball inside a closed skin (bvh/interior_ball.h): its radius on a known polyhedron, no ball
// for skins it cannot vouch for, every ray it proves blocked really hitting the skin (against
// the BVH and brute force), and renders with and without it equal to the bit.
#include "bvh/brute_force.h"
#include "bvh/bvh_test_scenes.h"
#include "bvh/interior_ball.h"
#include "bvh/traverse.h"
#include "bvh/triangle_bvh.h"
#include "gpu.h"
#include "render/render_fixture.h"
#include "render/scene_to_render.h"
#include "scene/default_scene.h"
#include "scene/overrides.h"
#include "scene/procedural_skin.h"
#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

namespace fg::test {
namespace {

// The mesh's bounds grown by `grow` times their extent on every side.
void bounds(const scene::Mesh& m, double grow, glm::dvec3& lo, glm::dvec3& hi) {
    lo = glm::dvec3(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const glm::vec3& p : m.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 e = grow * (hi - lo);
    lo -= e;
    hi += e;
}

// The ball of the whole mesh, for rays from within `grow` extents of it.
std::optional<glm::vec4> ball_of(const scene::Mesh& m, double grow = 1.0) {
    glm::dvec3 lo, hi;
    bounds(m, grow, lo, hi);
    return bvh::interior_ball(m, {0, uint32_t(m.triangles.size())}, lo, hi);
}

// The cube [-1, 1]^3: inradius 1 about the origin.
scene::Mesh cube() { return unit_cube(); }

// The icosahedron's inradius over its circumradius, sqrt((5 + 2 sqrt 5) / 15) (its vertices lie
// on the unit sphere): the ball of subdivision 0 at the margin.
TEST(InteriorBall, AnIcosahedronGetsItsInradiusLessTheMargin) {
    const scene::Mesh ico = scene::make_sphere({1.0f, -2.0f, 3.0f}, 2.0f, 0);
    glm::dvec3 lo, hi;
    bounds(ico, 1.0, lo, hi);
    const auto ball = bvh::interior_ball(ico, {0, uint32_t(ico.triangles.size())}, lo, hi);
    ASSERT_TRUE(ball);
    const double inradius = 2.0 * std::sqrt((5.0 + 2.0 * std::sqrt(5.0)) / 15.0);
    const double reach = glm::length(hi - lo) / 2.0; // the box is centred on the ball
    EXPECT_NEAR(ball->w, inradius * (1.0 - bvh::kInteriorBallMargin) - bvh::kBallRoundingUlps * FLT_EPSILON * reach,
                1e-5);
    EXPECT_LT(ball->w, inradius * (1.0 - bvh::kInteriorBallMargin));
    EXPECT_NEAR(glm::length(glm::vec3(*ball) - glm::vec3(1.0f, -2.0f, 3.0f)), 0.0f, 1e-6f);
}

TEST(InteriorBall, SkinsItCannotVouchForGetNone) {
    EXPECT_FALSE(ball_of(scene::make_plane({0, 0, 0}, {1, 1}, 4))) << "open";
    scene::Mesh holed = scene::make_sphere({0, 0, 0}, 1.0f, 2);
    holed.triangles.pop_back();
    EXPECT_FALSE(ball_of(holed)) << "a hole";
    scene::Mesh flipped = scene::make_sphere({0, 0, 0}, 1.0f, 2);
    std::swap(flipped.triangles[7].y, flipped.triangles[7].z);
    EXPECT_FALSE(ball_of(flipped)) << "one triangle wound the other way";
    scene::Mesh inverted = scene::make_sphere({0, 0, 0}, 1.0f, 2);
    for (glm::uvec3& t : inverted.triangles) std::swap(t.y, t.z);
    EXPECT_FALSE(ball_of(inverted)) << "closed but facing inwards";
    EXPECT_FALSE(ball_of(cube(), 1e7)) << "rays from so far that the rounding margin takes it all";
    // Two balls in one mesh: closed, but not star-shaped about the vertices' mean.
    scene::Mesh two = scene::make_sphere({-2, 0, 0}, 1.0f, 2);
    const scene::Mesh b = scene::make_sphere({2, 0, 0}, 1.0f, 2);
    const uint32_t base = uint32_t(two.positions.size());
    two.positions.insert(two.positions.end(), b.positions.begin(), b.positions.end());
    two.normals.insert(two.normals.end(), b.normals.begin(), b.normals.end());
    for (const glm::uvec3& t : b.triangles) two.triangles.push_back(t + base);
    EXPECT_FALSE(ball_of(two)) << "not star-shaped";
    // ... yet each of its two parts is.
    glm::dvec3 lo, hi;
    bounds(two, 1.0, lo, hi);
    const uint32_t half = uint32_t(b.triangles.size());
    const auto left = bvh::interior_ball(two, {0, half}, lo, hi), right = bvh::interior_ball(two, {half, half}, lo, hi);
    ASSERT_TRUE(left && right);
    EXPECT_NEAR(left->x, -2.0f, 1e-5f);
    EXPECT_NEAR(right->x, 2.0f, 1e-5f);
    EXPECT_FALSE(bvh::interior_ball(two, {half, half + 1}, lo, hi)) << "a part past the mesh's end";
    EXPECT_FALSE(ball_of(scene::Mesh{})) << "empty";
}

// Rays from around the skin (in its shell of fur, inside it, and just off its surface as the
// gather's origins are): each one the ball proves blocked hits a triangle, by the BVH traversal
// the device runs and, on a sample, by brute force. Deterministic seeds: a failure reproduces.
void check_proved_rays_hit(const scene::Mesh& skin, const char* name) {
    const auto ball = ball_of(skin);
    ASSERT_TRUE(ball) << name;
    const bvh::Bvh tree = bvh::build_triangle_bvh(skin);
    std::mt19937 rng(20261222);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    uint64_t proved = 0, rays = 0;
    for (int i = 0; i < 400000; ++i) {
        glm::vec3 origin;
        if (i % 2 == 0) { // just off a random point of the surface, on either side
            origin = point_off_skin(skin, rng, i % 4 == 0);
        } else { // anywhere from the centre out to twice the ball
            origin = glm::vec3(*ball) + random_direction(rng) * (2.0f * ball->w * u(rng));
        }
        const glm::vec3 w = random_direction(rng);
        ++rays;
        if (!bvh::ray_meets_ball(*ball, origin, w)) continue;
        ++proved;
        const bvh::Ray ray{origin, w, std::numeric_limits<float>::infinity()};
        ASSERT_TRUE(bvh::any_hit(tree, skin, ray)) << name << " ray " << i;
        if (i % 64 <= 1) {
            ASSERT_TRUE(bvh::brute_any_hit(skin, ray)) << name << " ray " << i;
        }
    }
    std::printf("%s: %llu of %llu rays proved blocked, every one hits\n", name, (unsigned long long)proved,
                (unsigned long long)rays);
    EXPECT_GT(proved, rays / 4) << name; // the proof is not empty
}

TEST(InteriorBall, EveryRayItProvesBlockedHitsTheSkin) {
    check_proved_rays_hit(scene::make_sphere({0, 0, 0}, 1.0f, 5), "furball's sphere");
    check_proved_rays_hit(scene::make_sphere({3, -1, 2}, 0.25f, 1), "coarse sphere");
    check_proved_rays_hit(tilted_ellipsoid(), "ellipsoid");
}

// Lines parallel to a face of the cube at 1 + delta from its centre (|delta| <= 0.02), from 8 to
// 4096 radii away and passing near the face's centre: those outside (delta > 0) miss the cube.
// Counts the rays the ball proves blocked and those of them that miss (BVH and brute force).
void face_grazing_rays(const glm::vec4& ball, uint64_t& proved, uint64_t& missed) {
    const scene::Mesh skin = cube();
    const bvh::Bvh tree = bvh::build_triangle_bvh(skin);
    std::mt19937 rng(4096);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    proved = missed = 0;
    for (int i = 0; i < 200000; ++i) {
        const float delta = 0.04f * u(rng) - 0.02f, far = std::exp2(3.0f + 9.0f * u(rng)),
                    phi = 6.2831853f * u(rng);
        const glm::vec3 o(1.0f + delta, far * std::cos(phi), far * std::sin(phi));
        const glm::vec3 aim(1.0f + delta, 0.2f * u(rng) - 0.1f, 0.2f * u(rng) - 0.1f);
        // The same line on one of the six faces: axes rotated, and mirrored for the far side.
        const int axis = i % 3;
        const float side = (i / 3) % 2 ? -1.0f : 1.0f;
        auto place = [&](const glm::vec3& v) {
            const glm::vec3 r = axis == 0 ? v : axis == 1 ? glm::vec3(v.z, v.x, v.y) : glm::vec3(v.y, v.z, v.x);
            return side * r;
        };
        const glm::vec3 origin = place(o), w = glm::normalize(place(aim) - origin);
        if (!bvh::ray_meets_ball(ball, origin, w)) continue;
        ++proved;
        const bvh::Ray ray{origin, w, std::numeric_limits<float>::infinity()};
        const bool hit = bvh::any_hit(tree, skin, ray);
        EXPECT_EQ(hit, bvh::brute_any_hit(skin, ray)) << "ray " << i;
        missed += hit ? 0 : 1;
    }
}

// Far from the ball the test's rounding is ulps of the origin's distance, not of the radius: the
// radius's margin for origins up to 4096 radii away keeps every proved line inside the cube.
// With a ball just larger than the inradius (a planted bug) the same rays find misses.
TEST(InteriorBall, LinesGrazingACubeFromFarAwayAreProvedOnlyWhenTheyHit) {
    const auto ball = ball_of(cube(), 2048.0); // origins within [-4097, 4097]^3
    ASSERT_TRUE(ball);
    EXPECT_NEAR(glm::length(glm::vec3(*ball)), 0.0f, 1e-6f);
    EXPECT_LT(ball->w, 1.0f);
    EXPECT_GT(ball->w, 0.98f);
    uint64_t proved = 0, missed = 0;
    face_grazing_rays(*ball, proved, missed);
    std::printf("cube, far grazing lines: %llu proved blocked, %llu of them miss\n", (unsigned long long)proved,
                (unsigned long long)missed);
    EXPECT_EQ(missed, 0u);
    EXPECT_GT(proved, 10000u); // the proof is not empty: many lines with delta < -0.014 pass inside
    face_grazing_rays(glm::vec4(glm::vec3(*ball), 1.005f), proved, missed);
    EXPECT_GT(missed, 100u) << "a ball reaching past the faces must be caught";
}

class InteriorBallRender : public GpuTest {};

// The ball only drops skin tests that would hit: every pixel the same to the bit with and
// without it, in the cache, reference and ray-traced modes, and the rays it proves are the ones
// no longer traced.
void check_renders_match(vk::Context& ctx, const scene::Scene& sc, const char* where) {
    SCOPED_TRACE(where);
    const auto setup = render::make_render_setup(sc);
    ASSERT_EQ(setup->scene.skin_parts.size(), 1u);
    check_shortcut_is_exact(
        ctx, *setup, render::camera_for_frame(sc, sc.camera.first_frame),
        [](render::RenderScene& scene, render::Quality&, bool on) {
            if (!on) scene.skin_parts.clear();
        },
        [&](const char* name, render::OcclusionMode mode, const gpu::RenderCounters& a, const gpu::RenderCounters& b) {
            EXPECT_EQ(b.proved_rays, 0u);
            EXPECT_GT(a.proved_rays, 0u);
            // Where no layer skips the rays into deep fur first, the ball proves a large share.
            if (mode == render::OcclusionMode::Raytraced) {
                EXPECT_GT(a.proved_rays, a.gather_rays / 5);
            }
            EXPECT_EQ(a.skipped_rays, b.skipped_rays);
            EXPECT_EQ(a.gather_rays + a.skin_shading_rays + a.proved_rays, b.gather_rays + b.skin_shading_rays);
            std::printf("%s, %s: %llu gather rays traced, %llu proved blocked (%llu traced without the ball)\n",
                        where, name, (unsigned long long)a.gather_rays, (unsigned long long)a.proved_rays,
                        (unsigned long long)b.gather_rays);
        });
}

TEST_F(InteriorBallRender, ImagesAreTheSameToTheBitWithAndWithoutTheBall) {
    scene::Scene sc = scene::default_scene();
    scene::apply_override(sc, "spp", "1");
    scene::apply_override(sc, "resolution", "64x48");
    check_renders_match(ctx(), sc, "at the origin");
    // Far from the world's origin: the renderer shifts the scene to its centre, and the ball is
    // taken from the shifted float skin.
    const glm::vec3 away(1.0e4f, -3.0e3f, 7.0e3f);
    const glm::mat4 move = glm::translate(glm::mat4(1.0f), away);
    for (scene::Mesh& m : sc.meshes) scene::transform_mesh(m, move);
    for (scene::Groom& g : sc.groom_data) scene::transform_groom(g, move);
    for (scene::Groom& g : sc.child_data) scene::transform_groom(g, move);
    sc.camera.eye += away;
    sc.camera.target += away;
    check_renders_match(ctx(), sc, "moved 1e4 away");
}

} // namespace
} // namespace fg::test
