// The ball around the skin (bvh/bounding_ball.h): it holds every vertex with no more than its
// margins, every ray it proves to miss misses the skin (against the BVH and brute force, from
// near and from far, grazing the corners a cube shares with its ball), a ball a little too small
// is caught, and renders with and without it are the same to the bit.
#include "bvh/bounding_ball.h"
#include "bvh/brute_force.h"
#include "bvh/bvh_test_scenes.h"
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

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

namespace fg::test {
namespace {

// The ball for ray origins within `reach` of the mesh's vertices' box (on every side).
std::optional<glm::vec4> bound_of(const scene::Mesh& m, double reach) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const glm::vec3& p : m.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    return bvh::bounding_ball(m, lo - reach, hi + reach);
}

// The cube [-1, 1]^3: its ball touches it at the eight corners only.
scene::Mesh cube() { return unit_cube(); }

TEST(BoundingBall, HoldsEveryVertexWithItsMarginOnly) {
    const scene::Mesh s = scene::make_sphere({3, -1, 2}, 0.25f, 3);
    const auto b = bound_of(s, 1.0);
    ASSERT_TRUE(b);
    EXPECT_NEAR(glm::length(glm::vec3(*b) - glm::vec3(3, -1, 2)), 0.0f, 1e-5f);
    for (const glm::vec3& p : s.positions) EXPECT_LE(glm::length(p - glm::vec3(*b)), b->w);
    EXPECT_GT(b->w, 0.25f);
    EXPECT_LT(b->w, 0.25f * 1.0002f); // the relative margin 1e-4 and ulps of the reach
    const auto c = bound_of(cube(), 0.0);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->w, std::sqrt(3.0f), 1e-3f);
    EXPECT_FALSE(bvh::bounding_ball(scene::Mesh{}, glm::dvec3(-1), glm::dvec3(1))) << "no triangles";
    scene::Mesh bad = cube();
    bad.positions[5].y = std::numeric_limits<float>::infinity();
    EXPECT_FALSE(bound_of(bad, 0.0)) << "a vertex at infinity";
}

// Rays from around the skin, as the gather's are (just off its surface, in a shell of fur above
// it, and from anywhere out to four radii): each one the ball proves to miss misses by the BVH
// traversal the device runs and, on a sample, by brute force. Deterministic seeds: a failure
// reproduces.
void check_culled_rays_miss(const scene::Mesh& skin, const char* name) {
    const auto ball = bound_of(skin, 4.0 * std::sqrt(3.0) * 4.0);
    ASSERT_TRUE(ball) << name;
    const bvh::Bvh tree = bvh::build_triangle_bvh(skin);
    std::mt19937 rng(20261222);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    uint64_t culled = 0, rays = 0;
    for (int i = 0; i < 400000; ++i) {
        glm::vec3 origin;
        if (i % 2 == 0) { // in a shell of fur: a point just off the surface, pushed out from the
                          // centre by up to half its distance (near the ball's edge, inside or out)
            const glm::vec3 c(*ball);
            origin = c + (point_off_skin(skin, rng, true) - c) * (i % 4 == 0 ? 1.0f : 1.0f + 0.5f * u(rng));
        } else { // from the centre out to four radii
            origin = glm::vec3(*ball) + random_direction(rng) * (4.0f * ball->w * u(rng));
        }
        const glm::vec3 w = random_direction(rng);
        ++rays;
        if (bvh::ray_may_reach_ball(*ball, origin, w)) continue;
        ++culled;
        const bvh::Ray ray{origin, w, std::numeric_limits<float>::infinity()};
        ASSERT_FALSE(bvh::any_hit(tree, skin, ray)) << name << " ray " << i;
        if (i % 64 <= 1) {
            ASSERT_FALSE(bvh::brute_any_hit(skin, ray)) << name << " ray " << i;
        }
    }
    std::printf("%s: %llu of %llu rays proved to miss, none hits\n", name, (unsigned long long)culled,
                (unsigned long long)rays);
    EXPECT_GT(culled, rays / 4) << name; // the proof is not empty
}

TEST(BoundingBall, EveryRayItProvesToMissMissesTheSkin) {
    check_culled_rays_miss(scene::make_sphere({0, 0, 0}, 1.0f, 5), "furball's sphere");
    check_culled_rays_miss(scene::make_sphere({3, -1, 2}, 0.25f, 1), "coarse sphere");
    check_culled_rays_miss(tilted_ellipsoid(), "ellipsoid");
    check_culled_rays_miss(cube(), "cube");
}

// Rays from 8 to 4096 radii away, grazing points of the cube within 0.01 of a corner (where it
// touches its ball) along a tangent of the sphere through that point: the ball must never prove
// one that hits the cube a miss; a ball a thousandth short of the corners (a planted bug) does.
uint64_t corner_rays_culled(const glm::vec4& ball) {
    const scene::Mesh skin = cube();
    const bvh::Bvh tree = bvh::build_triangle_bvh(skin);
    std::mt19937 rng(4096);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    uint64_t culled = 0;
    for (int i = 0; i < 100000; ++i) {
        const glm::vec3 corner(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
        // A point on one of the corner's three faces, up to 0.01 from it along the other two axes.
        glm::vec3 aim = corner;
        const int face = (i >> 3) % 3;
        for (int a = 0; a < 3; ++a)
            if (a != face) aim[a] -= corner[a] * 0.01f * u(rng);
        // Along a tangent of the sphere through the aim (about c), the line nearest the ball's edge.
        const glm::vec3 n = glm::normalize(aim), r = random_direction(rng);
        const glm::vec3 along = glm::normalize(r - glm::dot(r, n) * n);
        const glm::vec3 origin = aim - along * (ball.w * std::exp2(3.0f + 9.0f * u(rng)));
        const glm::vec3 w = glm::normalize(aim - origin);
        const bvh::Ray ray{origin, w, std::numeric_limits<float>::infinity()};
        if (!bvh::any_hit(tree, skin, ray)) continue; // rounding may let a few slip past an edge
        if (!bvh::ray_may_reach_ball(ball, origin, w)) ++culled;
    }
    return culled;
}

TEST(BoundingBall, RaysHittingACubeNearItsCornersFromFarAwayAreNeverCulled) {
    const auto ball = bound_of(cube(), 4096.0 * 2.0);
    ASSERT_TRUE(ball);
    EXPECT_EQ(corner_rays_culled(*ball), 0u);
    EXPECT_GT(corner_rays_culled(glm::vec4(glm::vec3(*ball), 0.999f * std::sqrt(3.0f))), 1000u)
        << "a ball short of the corners must be caught";
}

class BoundingBallRender : public GpuTest {};

// The ball only drops skin tests that would miss (the gathers' and the skin visibility's camera
// rays): every pixel the same to the bit with and without it, in the cache, reference and
// ray-traced modes, and the gather rays it culls are the ones no longer traced (in the layer's
// modes; the ray-traced mode still traces their hair).
void check_renders_match(vk::Context& ctx, const scene::Scene& sc, const char* where,
                         const std::optional<render::CameraDesc>& camera = std::nullopt) {
    SCOPED_TRACE(where);
    const auto setup = render::make_render_setup(sc);
    check_shortcut_is_exact(
        ctx, *setup, camera ? *camera : render::camera_for_frame(sc, sc.camera.first_frame),
        [](render::RenderScene& scene, render::Quality&, bool on) { scene.bound_skin = on; },
        [&](const char* name, render::OcclusionMode mode, const gpu::RenderCounters& a, const gpu::RenderCounters& b) {
            EXPECT_EQ(b.culled_rays, 0u);
            EXPECT_GT(a.culled_rays, 0u);
            EXPECT_EQ(a.skipped_rays, b.skipped_rays);
            EXPECT_EQ(a.proved_rays, b.proved_rays);
            if (mode == render::OcclusionMode::Raytraced) {
                EXPECT_EQ(a.gather_rays, b.gather_rays);
            } else {
                EXPECT_EQ(a.gather_rays + a.culled_rays, b.gather_rays);
            }
            std::printf("%s, %s: %llu gather rays traced, %llu culled (%llu traced without the ball)\n", where,
                        name, (unsigned long long)a.gather_rays, (unsigned long long)a.culled_rays,
                        (unsigned long long)b.gather_rays);
        });
}

TEST_F(BoundingBallRender, ImagesAreTheSameToTheBitWithAndWithoutTheBall) {
    scene::Scene sc = scene::default_scene();
    scene::apply_override(sc, "spp", "1");
    scene::apply_override(sc, "resolution", "64x48");
    check_renders_match(ctx(), sc, "at the origin");
    // The camera 2000 radii away (the ball's radius covers the rounding of origins in the scene's
    // bounds; the skin visibility's camera rays add the eye's own): the furball fills the frame.
    render::CameraDesc far = render::camera_for_frame(sc, sc.camera.first_frame);
    far.eye = far.target + 2000.0f * glm::normalize(far.eye - far.target);
    far.fov_y_degrees = 0.1f;
    check_renders_match(ctx(), sc, "seen from 2000 radii", far);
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
