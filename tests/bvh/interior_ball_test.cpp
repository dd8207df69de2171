// The ball inside a closed skin (bvh/interior_ball.h): its radius on a known polyhedron, no ball
// for skins it cannot vouch for, every ray it proves blocked really hitting the skin (against
// the BVH and brute force), and renders with and without it equal to the bit.
#include "bvh/brute_force.h"
#include "bvh/interior_ball.h"
#include "bvh/ray_offset.h"
#include "bvh/traverse.h"
#include "bvh/triangle_bvh.h"
#include "gpu.h"
#include "render/renderer.h"
#include "render/scene_to_render.h"
#include "scene/default_scene.h"
#include "scene/overrides.h"
#include "scene/procedural_skin.h"
#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

namespace fg::test {
namespace {

glm::vec3 random_unit(std::mt19937& rng) {
    std::normal_distribution<float> g;
    for (;;) {
        const glm::vec3 v(g(rng), g(rng), g(rng));
        if (glm::dot(v, v) > 1e-6f) return glm::normalize(v);
    }
}

// The icosahedron's inradius over its circumradius, sqrt((5 + 2 sqrt 5) / 15) (its vertices lie
// on the unit sphere): the ball of subdivision 0 at the margin.
TEST(InteriorBall, AnIcosahedronGetsItsInradiusLessTheMargin) {
    const auto ball = bvh::interior_ball(scene::make_sphere({1.0f, -2.0f, 3.0f}, 2.0f, 0));
    ASSERT_TRUE(ball);
    const double inradius = 2.0 * std::sqrt((5.0 + 2.0 * std::sqrt(5.0)) / 15.0);
    EXPECT_NEAR(ball->w, inradius * (1.0 - bvh::kInteriorBallMargin), 1e-5);
    EXPECT_NEAR(glm::length(glm::vec3(*ball) - glm::vec3(1.0f, -2.0f, 3.0f)), 0.0f, 1e-6f);
}

TEST(InteriorBall, SkinsItCannotVouchForGetNone) {
    EXPECT_FALSE(bvh::interior_ball(scene::make_plane({0, 0, 0}, {1, 1}, 4))) << "open";
    scene::Mesh holed = scene::make_sphere({0, 0, 0}, 1.0f, 2);
    holed.triangles.pop_back();
    EXPECT_FALSE(bvh::interior_ball(holed)) << "a hole";
    scene::Mesh flipped = scene::make_sphere({0, 0, 0}, 1.0f, 2);
    std::swap(flipped.triangles[7].y, flipped.triangles[7].z);
    EXPECT_FALSE(bvh::interior_ball(flipped)) << "one triangle wound the other way";
    // Two balls in one mesh: closed, but not star-shaped about the vertices' mean.
    scene::Mesh two = scene::make_sphere({-2, 0, 0}, 1.0f, 2);
    const scene::Mesh b = scene::make_sphere({2, 0, 0}, 1.0f, 2);
    const uint32_t base = uint32_t(two.positions.size());
    two.positions.insert(two.positions.end(), b.positions.begin(), b.positions.end());
    two.normals.insert(two.normals.end(), b.normals.begin(), b.normals.end());
    for (const glm::uvec3& t : b.triangles) two.triangles.push_back(t + base);
    EXPECT_FALSE(bvh::interior_ball(two)) << "not star-shaped";
    EXPECT_FALSE(bvh::interior_ball(scene::Mesh{})) << "empty";
}

// Rays from around the skin (in its shell of fur, inside it, and just off its surface as the
// gather's origins are): each one the ball proves blocked hits a triangle, by the BVH traversal
// the device runs and, on a sample, by brute force. Deterministic seeds: a failure reproduces.
void check_proved_rays_hit(const scene::Mesh& skin, const char* name) {
    const auto ball = bvh::interior_ball(skin);
    ASSERT_TRUE(ball) << name;
    const bvh::Bvh tree = bvh::build_triangle_bvh(skin);
    std::mt19937 rng(20261222);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::uniform_int_distribution<std::size_t> tri(0, skin.triangles.size() - 1);
    uint64_t proved = 0, rays = 0;
    for (int i = 0; i < 400000; ++i) {
        glm::vec3 origin;
        if (i % 2 == 0) { // just off a random point of the surface, on either side
            const glm::uvec3 t = skin.triangles[tri(rng)];
            const glm::vec3 a = skin.positions[t.x], b = skin.positions[t.y], c = skin.positions[t.z];
            float s = u(rng), r = u(rng);
            if (s + r > 1.0f) s = 1.0f - s, r = 1.0f - r;
            const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
            origin = bvh::offset_ray_origin(a + s * (b - a) + r * (c - a), i % 4 == 0 ? n : -n);
        } else { // anywhere from the centre out to twice the ball
            origin = glm::vec3(*ball) + random_unit(rng) * (2.0f * ball->w * u(rng));
        }
        const glm::vec3 w = random_unit(rng);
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
    scene::Mesh ellipsoid = scene::make_sphere({0, 0, 0}, 1.0f, 3);
    scene::transform_mesh(ellipsoid, glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(1, 1, 0)),
                                                glm::vec3(3.0f, 1.0f, 0.5f)));
    check_proved_rays_hit(ellipsoid, "ellipsoid");
}

class InteriorBallRender : public GpuTest {};

// The ball only drops skin tests that would hit: every pixel the same to the bit with and
// without it, in the cache, reference and ray-traced modes, and the rays it proves are the ones
// no longer traced.
TEST_F(InteriorBallRender, ImagesAreTheSameToTheBitWithAndWithoutTheBall) {
    scene::Scene sc = scene::default_scene();
    scene::apply_override(sc, "spp", "1");
    scene::apply_override(sc, "resolution", "64x48");
    const auto setup = render::make_render_setup(sc);
    ASSERT_EQ(setup->scene.skin_balls.size(), 1u);
    const render::CameraDesc cam = render::camera_for_frame(sc, sc.camera.first_frame);
    struct Case {
        const char* name;
        render::OcclusionMode mode;
        bool cache;
    } cases[] = {{"volumetric", render::OcclusionMode::Volumetric, true},
                 {"reference", render::OcclusionMode::Volumetric, false},
                 {"raytraced", render::OcclusionMode::Raytraced, true}};
    for (const Case& c : cases) {
        render::RenderScene scene = setup->scene;
        scene.occlusion.mode = c.mode;
        render::Quality q = setup->quality;
        q.use_cache = c.cache;
        if (!c.cache) q.diffuse_rays = q.specular_rays = 16;
        render::Frame with, without;
        {
            render::Renderer r(ctx(), scene, q);
            with = r.render(cam);
        }
        scene.skin_balls.clear();
        {
            render::Renderer r(ctx(), scene, q);
            without = r.render(cam);
        }
        ASSERT_EQ(with.pixels.size(), without.pixels.size());
        EXPECT_EQ(std::memcmp(with.pixels.data(), without.pixels.data(),
                              with.pixels.size() * sizeof(gpu::PixelOut)), 0) << c.name;
        const gpu::RenderCounters &a = with.stats.counters, &b = without.stats.counters;
        EXPECT_EQ(b.proved_rays, 0u) << c.name;
        EXPECT_GT(a.proved_rays, 0u) << c.name;
        // Where no layer skips the rays into deep fur first, the ball proves a large share.
        if (c.mode == render::OcclusionMode::Raytraced) {
            EXPECT_GT(a.proved_rays, a.gather_rays / 5) << c.name;
        }
        EXPECT_EQ(a.skipped_rays, b.skipped_rays) << c.name;
        EXPECT_EQ(a.gather_rays + a.proved_rays, b.gather_rays) << c.name;
        std::printf("%s: %llu gather rays traced, %llu proved blocked (%llu traced without the ball)\n", c.name,
                    (unsigned long long)a.gather_rays, (unsigned long long)a.proved_rays,
                    (unsigned long long)b.gather_rays);
    }
}

} // namespace
} // namespace fg::test
