// Exact culling of gather rays (shaders/shared/ray_cull_layout.h): the conservative geometric
// tests at their edges, the direction bins against their cones, culled rays against every skin
// triangle (brute force) on the furball and the bear, and renders with and without culling
// equal to the bit.
#include "bvh/brute_force.h"
#include "bvh/direction_mask.h"
#include "bvh/ray_offset.h"
#include "bvh/traverse.h"
#include "bvh/triangle_bvh.h"
#include "ray_cull_layout.h"
#include "gpu.h"
#include "render/render_fixture.h"
#include "render/ray_cull.h"
#include "render/renderer.h"
#include "render/scene_to_render.h"
#include "scene/default_scene.h"
#include "scene/scene_json.h"
#include "scene/procedural_skin.h"
#include "scene/scene_assets.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

namespace fg::test {
namespace {

using bvh::DirectionCone;
using bvh::DirectionMask;

bool bin_clear(const DirectionMask& m, uint32_t bin) { return ((m[bin >> 5] >> (bin & 31u)) & 1u) == 0; }

// The support planes on a ball of radius 1 from a point at height h above its north pole:
// a cleared bin's directions miss every triangle; the bins whose cone lies well above the
// horizon are cleared; a point on the skin, closer than the margin or inside it clears nothing.
TEST(RayCullGeometry, SupportPlanesClearOnlyWhatMissesTheSkin) {
    const scene::Mesh ball = scene::make_sphere({0, 0, 0}, 1.0f, 4);
    const bvh::SkinSupport support(ball);
    EXPECT_EQ(support.planes(), 32u * 32u);
    const uint32_t side = gpu::kRayCullSide;
    std::vector<DirectionCone> cones;
    for (uint32_t row = 0; row < side; ++row)
        for (uint32_t col = 0; col < side; ++col) cones.push_back(bvh::cell_cone(side, col, row));
    const glm::dvec3 up(0, 1, 0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(0.001, 0.999);
    for (double h : {0.02, 0.1, 0.4}) {
        const glm::dvec3 o(0, 1 + h, 0);
        const DirectionMask m = support.mask({{o}, 0.0});
        uint32_t cleared = 0;
        for (uint32_t b = 0; b < side * side; ++b) {
            const DirectionCone& c = cones[b];
            if (bin_clear(m, b)) {
                ++cleared;
                for (int i = 0; i < 64; ++i) { // directions of the bin: its octahedral cell decoded
                    const double u = -1.0 + 2.0 * ((b % side) + unit(rng)) / side;
                    const double v = -1.0 + 2.0 * ((b / side) + unit(rng)) / side;
                    const double z = 1.0 - std::abs(u) - std::abs(v);
                    glm::dvec3 w(u, v, z);
                    if (z < 0) w = {(1 - std::abs(v)) * (u >= 0 ? 1 : -1), (1 - std::abs(u)) * (v >= 0 ? 1 : -1), z};
                    w = glm::normalize(w);
                    ASSERT_EQ(bvh::direction_bin(glm::vec3(w), side), b);
                    ASSERT_FALSE(bvh::brute_any_hit(ball, {glm::vec3(o), glm::vec3(w)})) << "h " << h << " bin " << b;
                }
            }
            // The horizon from height h lies acos(1 / (1 + h)) below the horizontal; planes
            // every ~0.1 rad: a cone 0.25 rad above it has a plane to prove it by.
            const double horizon = std::acos(1.0 / (1.0 + h));
            const double lowest = std::numbers::pi / 2 - std::acos(glm::dot(c.axis, up)) - c.half_angle; // elevation
            if (lowest > -horizon + 0.25) {
                EXPECT_TRUE(bin_clear(m, b)) << "h " << h << " bin " << b;
            }
        }
        EXPECT_GT(cleared, side * side / 3) << h;
    }
    const DirectionMask full{~0u, ~0u, ~0u, ~0u, ~0u, ~0u, ~0u, ~0u};
    // On the skin's top vertex, within the margin (2e-5 of the scale) or inside: no proof.
    for (double h : {0.0, 1e-6, -0.1, -0.99}) EXPECT_EQ(support.mask({{glm::dvec3(0, 1 + h, 0)}, 0.0}), full) << h;
    // Grown origins: a hull 0.1 above the pole grown by 0.1 reaches the skin: no proof.
    EXPECT_EQ(support.mask({{glm::dvec3(0, 1.1, 0)}, 0.1}), full);
    // No origins: nothing to prove.
    EXPECT_EQ(support.mask({}), full);
    // The lowest of several origins decides: adding one on the skin undoes every proof.
    EXPECT_EQ(support.mask({{glm::dvec3(0, 1.4, 0), glm::dvec3(0, 1.0, 0)}, 0.0}), full);
}

// Every direction lies in the cone of the bin it is binned to: random ones, the axes, the
// seams of the octahedral map (a zero component, signed zeros) and the cell corners.
TEST(RayCullGeometry, EveryDirectionLiesInItsBinsCone) {
    const uint32_t side = gpu::kRayCullSide;
    std::vector<DirectionCone> cones;
    for (uint32_t row = 0; row < side; ++row)
        for (uint32_t col = 0; col < side; ++col) {
            cones.push_back(bvh::cell_cone(side, col, row));
            EXPECT_LT(cones.back().half_angle, 0.31) << col << "," << row; // cells of up to 17 degrees
        }
    std::vector<glm::vec3> dirs;
    std::mt19937 rng(5);
    std::normal_distribution<float> g;
    for (int i = 0; i < 200000; ++i) dirs.emplace_back(g(rng), g(rng), g(rng));
    for (float x : {-1.0f, -0.0f, 0.0f, 0.3f, 1.0f})
        for (float y : {-1.0f, -0.0f, 0.0f, -0.7f, 1.0f})
            for (float z : {-1.0f, -0.0f, 0.0f, 0.5f, 1.0f}) dirs.emplace_back(x, y, z);
    for (int i = 0; i < 20000; ++i) { // on the seams x = 0, y = 0, z = 0
        glm::vec3 d(g(rng), g(rng), g(rng));
        d[i % 3] = (i & 8) ? 0.0f : -0.0f;
        dirs.push_back(d);
    }
    for (uint32_t row = 0; row <= side; ++row) // the octahedral grid's corners
        for (uint32_t col = 0; col <= side; ++col) {
            const double u = -1.0 + 2.0 * col / side, v = -1.0 + 2.0 * row / side;
            const double z = 1.0 - std::abs(u) - std::abs(v);
            glm::dvec3 d(u, v, z);
            if (z < 0) d = {(1 - std::abs(v)) * (u >= 0 ? 1 : -1), (1 - std::abs(u)) * (v >= 0 ? 1 : -1), z};
            dirs.emplace_back(d);
        }
    std::size_t checked = 0;
    for (const glm::vec3& d : dirs) {
        if (d == glm::vec3(0.0f)) continue;
        const uint32_t bin = bvh::direction_bin(d, side);
        ASSERT_LT(bin, side * side);
        const DirectionCone& c = cones[bin];
        const double angle = std::acos(std::clamp(glm::dot(glm::normalize(glm::dvec3(d)), c.axis), -1.0, 1.0));
        // The margin is for GPU rounding: on the host the direction is inside without it.
        ASSERT_LE(angle, c.half_angle - 0.5 * bvh::kDirectionMargin)
            << d.x << " " << d.y << " " << d.z << " bin " << bin;
        ++checked;
    }
    EXPECT_GT(checked, 220000u);
}

// The GPU's shading point at s on a strand (hair_point.glsl) and its gather rays' origin
// (hair_gather.glsl), in the same float steps.
struct GpuPoint {
    glm::vec3 origin;
    float s; // as the shader recomputes it
};
GpuPoint gpu_point(const render::HairArrays& h, uint32_t strand, float s) {
    const glm::uvec4 info = h.strands[strand];
    uint32_t lo = info.x, hi = info.x + info.y - 1;
    while (hi - lo > 1) {
        const uint32_t mid = (lo + hi) / 2;
        if (h.frames[mid].w <= s) lo = mid; else hi = mid;
    }
    const float sa = h.frames[lo].w, sb = h.frames[lo + 1].w;
    const float t = sb > sa ? std::clamp((s - sa) / (sb - sa), 0.0f, 1.0f) : 0.0f;
    const glm::vec3 p = glm::mix(glm::vec3(h.points[lo]), glm::vec3(h.points[lo + 1]), t);
    return {bvh::offset_ray_origin(p, glm::vec3(h.strand_normals[strand])), glm::mix(sa, sb, t)};
}

// The shader's lookup (ray_cull.glsl): the range from the point's s, then the bin's bit.
bool bit_set(const std::vector<glm::uvec4>& m, uint32_t strand, float s, uint32_t bin) {
    const uint32_t range = std::min(uint32_t(s * float(gpu::kRayCullRanges)), gpu::kRayCullRanges - 1);
    const glm::uvec4 t = m[strand * gpu::kRayCullTexels + 2 * range + bin / 128];
    return ((t[(bin >> 5) & 3] >> (bin & 31)) & 1u) != 0;
}

// On sampled strands, points at the GPU's s values (k / N) and random ones, random directions:
// a ray in a clear bin must miss every skin triangle (brute force on a sample, the BVH on all).
// `share`: the fraction of the misses the masks must cull at least (what the test can fail on).
void check_culled_rays_miss(const render::RenderSetup& setup, uint32_t strands, const char* name,
                            double share) {
    const render::HairArrays& hair = setup.hair;
    const scene::Mesh& skin = setup.skin;
    const bvh::Bvh tree = bvh::build_triangle_bvh(skin);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<glm::uvec4> masks = render::skin_cull_masks(hair, skin);
    const double mask_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::mt19937 rng(11);
    std::uniform_int_distribution<uint32_t> pick(0, uint32_t(hair.strand_count()) - 1);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::normal_distribution<float> g;
    uint32_t rays = 0, culled = 0, misses = 0, brute = 0;
    for (uint32_t k = 0; k < strands; ++k) {
        const uint32_t strand = pick(rng);
        std::vector<float> ss = {gpu::kRayCullMinS, 1.0f};
        for (float n : {4.0f, 8.0f, 16.0f, 32.0f, 64.0f})
            for (float i = 1; i < n; ++i) ss.push_back(i / n);
        for (int i = 0; i < 8; ++i) ss.push_back(gpu::kRayCullMinS + (1.0f - gpu::kRayCullMinS) * unit(rng));
        for (float s : ss) {
            const GpuPoint p = gpu_point(hair, strand, s);
            if (!(p.s >= gpu::kRayCullMinS)) continue; // the shader would not cull here
            for (int r = 0; r < 16; ++r) {
                const glm::vec3 w = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
                ++rays;
                const bool hit = bvh::any_hit(tree, skin, {p.origin, w});
                if (!hit) ++misses;
                if (bit_set(masks, strand, p.s, bvh::direction_bin(w, gpu::kRayCullSide))) {
                    continue;
                }
                ++culled;
                ASSERT_FALSE(hit) << name << " strand " << strand << " s " << s;
                if (culled % 64 == 0) { // brute force: every triangle
                    ASSERT_FALSE(bvh::brute_any_hit(skin, {p.origin, w})) << name << " strand " << strand;
                    ++brute;
                }
            }
        }
    }
    std::printf("%s: masks of %zu strands in %.0f ms; %u rays from %u strands, %.1f%% miss the "
                "skin, %.1f%% culled (%.0f%% of the misses), %u culled rays checked against every "
                "triangle\n",
                name, hair.strand_count(), mask_ms, rays, strands, 100.0 * misses / rays, 100.0 * culled / rays,
                100.0 * culled / std::max(misses, 1u), brute);
    // The test must be able to fail: a fair share of the misses is culled.
    EXPECT_GT(double(culled), share * double(misses)) << name;
    EXPECT_GT(brute, 20u) << name;
}

TEST(RayCull, CulledRaysMissEverySkinTriangleOnTheFurball) {
    scene::Scene sc = scene::default_scene();
    // A sphere is its own hull: the support planes cull what its horizon allows (79% of the misses
    // of uniform directions; the rest lie in bins that straddle the horizon or at s < 1/32).
    check_culled_rays_miss(*render::make_render_setup(sc), 400, "furball", 0.7);
}

TEST(RayCull, CulledRaysMissEverySkinTriangleOnTheBear) {
    scene::Scene sc = scene::load_scene(std::filesystem::path(FURGATHER_SOURCE_DIR) / "scenes" / "bear.json");
    // Concave: only what lies beyond the bear's hull is culled (17% of the misses).
    check_culled_rays_miss(*render::make_render_setup(sc), 200, "bear", 0.1);
}

class RayCullRender : public GpuTest {};

// Culling drops only rays that miss: every pixel the same to the bit with and without it, in
// the cache, reference and ray-traced modes, and the rays it culls are the ones it no longer
// traces. Without the skin's bounding ball (tests/bvh/bounding_ball_test.cpp), so that the
// masks alone are measured.
TEST_F(RayCullRender, ImagesAreTheSameToTheBitWithAndWithoutCulling) {
    const ReadyScene fb = default_scene_with({{"spp", "1"}, {"resolution", "64x48"}});
    check_shortcut_is_exact(
        ctx(), *fb.setup, fb.cam,
        [](render::RenderScene& scene, render::Quality& q, bool on) {
            q.cull_rays = on;
            scene.bound_skin = false; // the skin's bounding ball would cull most of these rays first
        },
        [](const char* name, render::OcclusionMode mode, const gpu::RenderCounters& a, const gpu::RenderCounters& b) {
            EXPECT_EQ(b.culled_rays, 0u);
            EXPECT_GT(a.culled_rays, a.gather_rays / 10); // it culls a fair share
            EXPECT_EQ(a.skipped_rays, b.skipped_rays);
            if (mode == render::OcclusionMode::Raytraced) { // the hair is still traced
                EXPECT_EQ(a.gather_rays, b.gather_rays);
            } else {
                EXPECT_EQ(a.gather_rays + a.culled_rays, b.gather_rays);
            }
            std::printf("%s: %llu gather rays traced, %llu culled (%llu traced without culling)\n", name,
                        (unsigned long long)a.gather_rays, (unsigned long long)a.culled_rays,
                        (unsigned long long)b.gather_rays);
        });
}

} // namespace
} // namespace fg::test
