// The renderer on scenes with a known answer (docs/model.md 1.3, 1.5): a furnace, the volumetric
// slab, and a skin wall hiding half of the environment. Every check reads fully covered hair
// pixels of a real render through all six passes.
#include "image/environment.h"
#include "model/volumetric_occlusion_ref.h"
#include "render/render_fixture.h"
#include "scene/procedural_skin.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

namespace fg::test {
namespace {

using render::CameraDesc;
using render::Frame;

class AnalyticRender : public GpuTest {};

CameraDesc side_camera(glm::vec3 eye, glm::vec3 target, float fov, uint32_t w, uint32_t h) {
    CameraDesc c;
    c.eye = eye;
    c.target = target;
    c.up = {0.0f, 1.0f, 0.0f};
    c.fov_y_degrees = fov;
    c.width = w;
    c.height = h;
    return c;
}

// A white furnace (constant environment, no occlusion of any kind): every lobe estimator here
// is self-normalized, so hair must come out as exactly Kd + Ks up to float rounding; 1% is the
// issue's bound, and the test also holds the value through the cache's two-level blend, the
// frames of slanted and curved strands, Kajiya-Kay lobes and the reference path.
TEST_F(AnalyticRender, FurnaceGivesKdPlusKs) {
    scene::Groom g = straight_strand({-0.3f, -0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.04f);
    append_groom(g, straight_strand({0.1f, -0.4f, 0.0f}, glm::normalize(glm::vec3(0.5f, 1.0f, 0.3f)),
                                    0.9f, 0.04f));
    auto t = make_test_scene(g, std::nullopt, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f);
    t->scene.occlusion.mode = render::OcclusionMode::None;
    t->scene.hair_material.kd = {0.6f, 0.4f, 0.2f};
    t->scene.hair_material.ks = {0.3f, 0.25f, 0.2f};
    const glm::vec3 expect = t->scene.hair_material.kd + t->scene.hair_material.ks;
    struct Variant {
        const char* name;
        render::LobeModel model;
        bool importance, cache;
    } variants[] = {{"cone-shell, importance, cache", render::LobeModel::ConeShell, true, true},
                    {"cone-shell, uniform, cache", render::LobeModel::ConeShell, false, true},
                    {"kajiya-kay, cache", render::LobeModel::KajiyaKay, false, true},
                    {"cone-shell, reference", render::LobeModel::ConeShell, true, false}};
    for (const Variant& v : variants) {
        t->scene.hair_material.model = v.model;
        t->scene.hair_material.diffuse_importance = v.importance;
        t->quality.use_cache = v.cache;
        t->quality.diffuse_rays = 16;
        t->quality.specular_rays = 8;
        render::Renderer r(ctx(), t->scene, t->quality);
        const Frame f = r.render(side_camera({0, 0, 4}, {0, 0, 0}, 20.0f, 96, 72));
        std::size_t n = 0;
        for (const auto& p : f.pixels) {
            if (p.hair_coverage < 1.0f) continue;
            ++n;
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(p.beauty[c], expect[c], 0.01 * expect[c]) << v.name << " channel " << c;
        }
        EXPECT_GT(n, 100u) << v.name << ": too few hair pixels to mean anything";
    }
}

// More samples than one dispatch dimension can hold (65535 groups of 64 on lavapipe): the
// passes run as a 2D grid and still cover every sample exactly once.
TEST_F(AnalyticRender, FramesBeyondOneDispatchDimensionRenderCompletely) {
    scene::Groom g = straight_strand({-0.3f, -0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.04f);
    auto t = make_test_scene(g, std::nullopt, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f);
    t->scene.occlusion.mode = render::OcclusionMode::None;
    t->quality.diffuse_rays = 4;
    t->quality.specular_rays = 4;
    const uint32_t w = 1100, h = 1000; // 4.4M samples at 4 spp: 68750 groups
    ASSERT_GT(uint64_t(w) * h * t->quality.spp / gpu::kRenderGroupSize,
              uint64_t(ctx().info().limits.maxComputeWorkGroupCount[0]));
    render::Renderer r(ctx(), t->scene, t->quality);
    const Frame f = r.render(side_camera({0, 0, 4}, {0, 0, 0}, 20.0f, w, h));
    const glm::vec3 expect = t->scene.hair_material.kd + t->scene.hair_material.ks;
    std::size_t hair = 0;
    for (const auto& p : f.pixels) {
        if (p.hair_coverage < 1.0f) continue;
        ++hair;
        ASSERT_NEAR(p.beauty.g, expect.g, 0.01 * expect.g);
    }
    EXPECT_GT(hair, 10000u);
    EXPECT_EQ(f.stats.counters.resolved_samples, uint64_t(w) * h * t->quality.spp);
    // Every sample was resolved: coverage counts add up to the samples that hit hair.
    EXPECT_EQ(f.stats.counters.hair_samples,
              uint64_t(std::llround(std::accumulate(f.pixels.begin(), f.pixels.end(), 0.0,
                                                    [](double a, const gpu::PixelOut& p) {
                                                        return a + p.hair_coverage * 4.0;
                                                    }))));
}

// L_d at height h of a strand standing on a flat skin along N_O, lit by a constant unit
// environment: downward rays hit the skin, upward ones cross (1 - h) / cos(theta) of a layer of
// optical depth `density`, and the full-sphere diffuse lobe weighs them by sin(theta):
//   L_d(h) = (2 / pi) Int_0^{pi/2} sin^2(theta) T(h, cos theta) dtheta.
double slab_diffuse(double h, double density) {
    const int n = 20000; // midpoint rule: error ~1e-9, far below the test's tolerance
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double th = (i + 0.5) * (std::numbers::pi / 2) / n;
        sum += std::sin(th) * std::sin(th) * model::volumetric_transmittance(h, std::cos(th), density);
    }
    return 2.0 / std::numbers::pi * sum * (std::numbers::pi / 2) / n;
}

TEST_F(AnalyticRender, FlatSkinSlabMatchesTheClosedForm) {
    const float density = 1.5f;
    scene::Groom g = straight_strand({0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.04f, 32);
    // A skin far wider than the strand is tall: it blocks every downward ray.
    scene::Mesh plane = scene::make_plane({0.0f, 0.0f, 0.0f}, {2000.0f, 2000.0f}, 1);
    auto t = make_test_scene(g, plane, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f);
    ASSERT_FLOAT_EQ(t->layer_thickness, 1.0f);
    t->scene.occlusion = {render::OcclusionMode::Volumetric, density, true};
    t->scene.hair_material.kd = {1.0f, 1.0f, 1.0f};
    t->scene.hair_material.ks = {0.0f, 0.0f, 0.0f};
    t->quality.use_cache = false; // reference: each sample gathers at its own height
    t->quality.spp = 1;
    t->quality.diffuse_rays = 2048;
    const uint32_t w = 48, h = 96;
    const float fov = 12.0f, dist = 6.0f;
    render::Renderer r(ctx(), t->scene, t->quality);
    const Frame f = r.render(side_camera({0, 0.5f, dist}, {0, 0.5f, 0}, fov, w, h));
    const double half_extent = std::tan(glm::radians(fov) / 2) * dist;
    int rows = 0;
    for (double target : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        // The pixel row whose centre looks at height `target` on the strand's axis.
        const uint32_t y = uint32_t((1.0 - (target - 0.5) / half_extent) * 0.5 * h);
        const double row_h = 0.5 + (1.0 - 2.0 * (y + 0.5) / h) * half_extent;
        const double got = mean_over_hair(f, [](const gpu::PixelOut& p) { return double(p.beauty.g); },
                                          [&](uint32_t, uint32_t py) { return py == y; });
        const double want = slab_diffuse(row_h, density);
        // 2%: 2048 stratified rays per sample (noise ~0.3%), plus the spread of the samples'
        // heights within the row (half a pixel, 0.7% of the layer, times dL/dh < 1).
        EXPECT_NEAR(got, want, 0.02 * want) << "height " << row_h;
        std::printf("slab: h %.3f rendered %.5f closed form %.5f (%+.2f%%)\n", row_h, got, want,
                    100.0 * (got - want) / want);
        ++rows;
    }
    EXPECT_EQ(rows, 5);
    // The closed form itself: fully exposed tip sees half of the diffuse lobe's weight.
    EXPECT_NEAR(slab_diffuse(1.0, density), 0.5, 1e-6);
}

// A wall of skin beside a vertical strand hides one half-space of directions. The full-sphere
// diffuse lobe is symmetric about the strand, so exactly half of its weight sees the white
// environment: L_d = 1/2 (the wall is finite: it misses about 0.3/50 of a radian, < 0.5%).
TEST_F(AnalyticRender, SkinWallHidesHalfTheEnvironment) {
    scene::Mesh wall;
    wall.source = "wall";
    const float e = 50.0f;
    wall.positions = {{0, -e, -e}, {0, e, -e}, {0, e, e}, {0, -e, e}};
    wall.normals.assign(4, {1.0f, 0.0f, 0.0f});
    wall.triangles = {{0, 1, 2}, {0, 2, 3}}; // counter-clockwise seen from +x
    scene::Groom g = straight_strand({0.3f, -0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.04f);
    auto t = make_test_scene(g, wall, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f);
    t->scene.occlusion = {render::OcclusionMode::None, 0.0f, true};
    t->scene.hair_material.kd = {1.0f, 1.0f, 1.0f};
    t->scene.hair_material.ks = {0.0f, 0.0f, 0.0f};
    t->quality.diffuse_rays = 256;
    const CameraDesc cam = side_camera({4.0f, 0.0f, 0.0f}, {0.3f, 0.0f, 0.0f}, 20.0f, 72, 96);
    render::Renderer r(ctx(), t->scene, t->quality);
    const double walled = mean_over_hair(r.render(cam), [](const gpu::PixelOut& p) { return double(p.beauty.r); });
    EXPECT_NEAR(walled, 0.5, 0.01);
    // The same strand with skin occlusion off sees everything.
    t->scene.occlusion.skin = false;
    render::Renderer open(ctx(), t->scene, t->quality);
    const double free = mean_over_hair(open.render(cam), [](const gpu::PixelOut& p) { return double(p.beauty.r); });
    EXPECT_NEAR(free, 1.0, 1e-3);
}

} // namespace
} // namespace fg::test
