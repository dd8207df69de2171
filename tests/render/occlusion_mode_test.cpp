// The three hair occlusion modes on one small furred ball: none, the volumetric approximation
// and ray tracing through the hair BVH. Occlusion can only darken; the two approximations of
// the same fur must land near each other; and ray-traced mode really traces the hair. The
// hybrid (near_distance) at its two limits: the layer alone, and ray tracing.
#include "image/environment.h"
#include "render/render_fixture.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"

#include <cmath>
#include <cstdio>

namespace fg::test {
namespace {

class OcclusionModes : public GpuTest {};

// The ball both comparisons render: 1500 strands of length 0.2 on a sphere of radius 0.5 under
// a white sky, 8 / 4 gather rays, one sample per pixel.
auto furred_ball() {
    const scene::Mesh ball = scene::make_sphere({0.0f, 0.0f, 0.0f}, 0.5f, 3);
    scene::GrowParams grow;
    grow.count = 1500;
    grow.length = 0.2f;
    grow.points = 6;
    grow.root_radius = 0.008f;
    grow.tip_radius = 0.004f;
    auto t = make_test_scene(scene::grow_groom(ball, grow), ball,
                             image::constant_environment({1.0f, 1.0f, 1.0f}), 0.2f);
    t->quality.diffuse_rays = 8;
    t->quality.specular_rays = 4;
    t->quality.spp = 1;
    return t;
}

TEST_F(OcclusionModes, NoneVolumetricAndRaytracedAgreeInOrder) {
    auto t = furred_ball();
    // The material and cache this comparison was made with, from before the render structs
    // took the scene format's defaults. At those defaults (kd .35/.22/.12, ks .25, a 10-degree
    // specular half-width, 2 pixels per cache point) the same ball gives volumetric 0.0594
    // against ray-traced 0.1415, 2.4x apart: the fixed density 2 is too dense for this fur.
    t->scene.hair_material.kd = {0.50f, 0.36f, 0.24f};
    t->scene.hair_material.ks = {0.20f, 0.20f, 0.20f};
    t->scene.hair_material.specular_half_width = 0.26f;
    t->quality.cache.diffuse_density_px = 8.0f;
    t->quality.cache.specular_density_px = 8.0f;
    t->quality.cache.min_points = 1.0f;
    render::CameraDesc cam;
    cam.eye = {0.0f, 0.0f, 2.2f};
    cam.width = 48;
    cam.height = 48;
    auto mean_with = [&](render::OcclusionMode mode, float density, render::FrameStats* stats) {
        t->scene.occlusion = {mode, density, true};
        render::Renderer r(ctx(), t->scene, t->quality);
        const render::Frame f = r.render(cam);
        for (const auto& p : f.pixels)
            for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(p.beauty[c]));
        if (stats) *stats = f.stats;
        return mean_over_hair(f, [](const gpu::PixelOut& p) { return double(p.beauty.g); });
    };
    render::FrameStats rt_stats, vol_stats;
    const double none = mean_with(render::OcclusionMode::None, 0.0f, nullptr);
    const double volumetric = mean_with(render::OcclusionMode::Volumetric, 2.0f, &vol_stats);
    const double raytraced = mean_with(render::OcclusionMode::Raytraced, 2.0f, &rt_stats);
    std::printf("hair mean: no hair occlusion %.4f, volumetric %.4f, ray-traced %.4f\n", none,
                volumetric, raytraced);
    EXPECT_LT(volumetric, none);
    EXPECT_LT(raytraced, none);
    // Both model the same fur; the volumetric layer's density is art-directed, so only a loose
    // agreement is meaningful: within a factor of two.
    EXPECT_LT(std::abs(std::log(volumetric / raytraced)), std::log(2.0));
    EXPECT_GT(rt_stats.counters.gather_rays, 0u);
    EXPECT_EQ(rt_stats.counters.skipped_rays, 0u) << "ray tracing skips no ray for transmittance";
}

// The hybrid traces the hair over near_distance layer thicknesses and applies the layer from
// where that range ends: over a range far past the whole scene it is the ray-traced mode (only
// rays with |mu| < 1e-6 keep any layer; at L = 1000, |mu| < 1e-3, the images differed by 1.4%:
// the gathers send many rays nearly perpendicular to N_O here), and over a vanishing range
// the layer alone (the far part from h + mu 1e-6). A wrong world scale of the range, an unbound
// hair BVH or a far part from the wrong height would break one end or the other.
TEST_F(OcclusionModes, TheHybridGoesFromTheLayerToRayTracing) {
    auto t = furred_ball();
    t->quality.cache.diffuse_density_px = 8.0f;
    t->quality.cache.specular_density_px = 8.0f;
    render::CameraDesc cam;
    cam.eye = {0.0f, 0.0f, 2.2f};
    cam.width = 48;
    cam.height = 48;
    auto frame = [&](render::OcclusionMode mode, float near, render::FrameStats* stats = nullptr) {
        t->scene.occlusion = {mode, 2.0f, true};
        t->scene.occlusion.near_distance = near;
        t->scene.occlusion.layer_thickness = t->layer_thickness;
        render::Renderer r(ctx(), t->scene, t->quality);
        render::Frame f = r.render(cam);
        if (stats) *stats = f.stats;
        return f;
    };
    const auto green = [](const gpu::PixelOut& p) { return double(p.beauty.g); };
    render::FrameStats far_stats;
    const render::Frame layer = frame(render::OcclusionMode::Volumetric, 0.0f);
    const render::Frame raytraced = frame(render::OcclusionMode::Raytraced, 0.0f);
    const render::Frame near = frame(render::OcclusionMode::Volumetric, 1e-6f);
    const render::Frame far = frame(render::OcclusionMode::Volumetric, 1e6f, &far_stats);
    const double e_far = relative_rmse_on_hair(far, raytraced), e_near = relative_rmse_on_hair(near, layer);
    const double m_layer = mean_over_hair(layer, green), m_rt = mean_over_hair(raytraced, green);
    std::printf("hair mean: layer %.4f, ray-traced %.4f; hybrid L 1e-6 %.4f (rel. RMSE vs layer %.2e), "
                "L 1e6 %.4f (vs ray-traced %.2e)\n", m_layer, m_rt, mean_over_hair(near, green), e_near,
                mean_over_hair(far, green), e_far);
    ASSERT_GT(std::abs(m_layer / m_rt - 1.0), 0.05) << "the two limits must differ for this to test anything";
    EXPECT_LT(e_far, 1e-3);
    EXPECT_LT(e_near, 1e-3);
    EXPECT_GT(far_stats.counters.gather_rays, 0u);
}

} // namespace
} // namespace fg::test
