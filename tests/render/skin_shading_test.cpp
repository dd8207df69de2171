// Skin seen by the camera (shaders/passes/skin_shade.comp): flat skin under a constant
// environment has a closed form, E / pi = L * 2 Int_0^1 mu T(0, mu) dmu, with T the fur
// layer's transmittance from the skin upward: 1 without occlusion or on bare skin (no strand
// near), the volumetric layer's under fur. Every skin sample of a real render through all
// passes, at spp 1 and 4.
#include "image/environment.h"
#include "model/volumetric_occlusion_ref.h"
#include "render/render_fixture.h"
#include "scene/procedural_skin.h"

#include <cmath>
#include <cstdio>

namespace fg::test {
namespace {

class SkinShading : public GpuTest,
                    public ::testing::WithParamInterface<uint32_t> {};

// 2 Int_0^1 mu T(0, mu) dmu by the midpoint rule (error ~1e-9).
double skin_irradiance_fraction(double density) {
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double mu = (i + 0.5) / n;
        sum += mu * model::volumetric_transmittance(0.0, mu, density);
    }
    return 2.0 * sum / n;
}

struct SkinStats {
    double mean = 0.0, min = 1e30, max = -1e30;
    uint64_t pixels = 0;
};

SkinStats skin_pixels(const render::Frame& f) {
    SkinStats s;
    double sum = 0.0;
    for (const gpu::PixelOut& p : f.pixels) {
        if (p.beauty.a < 1.0f || p.hair_coverage > 0.0f) continue;
        sum += p.beauty.g;
        s.min = std::min(s.min, double(p.beauty.g));
        s.max = std::max(s.max, double(p.beauty.g));
        ++s.pixels;
    }
    s.mean = s.pixels ? sum / double(s.pixels) : 0.0;
    return s;
}

// The flat skin tests' environment radiance, skin albedo, scene and view (64x48 of the plane).
constexpr float L = 2.0f, albedo = 0.4f;

std::unique_ptr<TestScene> flat_skin_scene(const scene::Groom& g, const scene::Mesh& plane, uint32_t spp) {
    auto t = make_test_scene(g, plane, image::constant_environment({L, L, L}), 1.0f);
    t->scene.skin_albedo = {albedo, albedo, albedo};
    t->quality.spp = spp;
    t->quality.skin_rays = 16;
    return t;
}

render::CameraDesc flat_skin_camera() { return look_at({0.0f, 3.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 64, 48); }

TEST_P(SkinShading, BareFlatSkinMatchesTheClosedForm) {
    const uint32_t spp = GetParam();
    // One short strand far off the plane (beyond any coverage radius, fur_coverage.h): the
    // frame is bare skin only.
    scene::Groom g = straight_strand({900.0f, 0.0f, 900.0f}, {0.0f, 1.0f, 0.0f}, 0.1f, 0.01f, 4);
    scene::Mesh plane = scene::make_plane({0.0f, 0.0f, 0.0f}, {40.0f, 40.0f}, 2);
    auto t = flat_skin_scene(g, plane, spp);
    const render::CameraDesc cam = flat_skin_camera();

    // No occlusion: every ray sees L, so each pixel is albedo * L up to float rounding (and a
    // self-intersecting ray, skin acne, would darken a pixel: the minimum catches it).
    t->scene.occlusion = {render::OcclusionMode::None, 0.0f, true};
    {
        render::Renderer r(ctx(), t->scene, t->quality);
        const render::Frame f = r.render(cam);
        const SkinStats s = skin_pixels(f);
        ASSERT_EQ(s.pixels, uint64_t(cam.width) * cam.height);
        EXPECT_NEAR(s.min, albedo * L, 1e-5);
        EXPECT_NEAR(s.max, albedo * L, 1e-5);
        EXPECT_EQ(f.stats.counters.skin_samples, uint64_t(cam.width) * cam.height * spp);
        EXPECT_EQ(f.stats.counters.skin_shading_rays, uint64_t(cam.width) * cam.height * 16);
    }
    // The strand is far off the plane: no root near any of its vertices, so the skin is bare
    // (render/fur_coverage.h) and the volumetric layer does not dim it at any density.
    t->scene.occlusion = {render::OcclusionMode::Volumetric, 2.0f, true};
    {
        render::Renderer r(ctx(), t->scene, t->quality);
        const SkinStats s = skin_pixels(r.render(cam));
        ASSERT_EQ(s.pixels, uint64_t(cam.width) * cam.height);
        EXPECT_NEAR(s.min, albedo * L, 1e-5);
        EXPECT_NEAR(s.max, albedo * L, 1e-5);
    }
}

TEST_P(SkinShading, FurredFlatSkinMatchesTheClosedForm) {
    const uint32_t spp = GetParam();
    // Short, hair-thin strands every 0.25 over [-15, 15]^2 (the view sees |x|, |z| < 7): the
    // skin in view is fully covered (R about 0.8, 32 roots of the regular grid per vertex's
    // disc), and the hair covers under 1% of any pixel, whose samples the statistics leave out.
    scene::Groom g;
    for (int i = 0; i <= 120; ++i)
        for (int j = 0; j <= 120; ++j)
            append_groom(g, straight_strand({-15.0f + 0.25f * float(i), 0.0f, -15.0f + 0.25f * float(j)},
                                            {0.0f, 1.0f, 0.0f}, 0.05f, 1e-4f, 4));
    // Coverage lives on the skin's vertices: a plane fine enough (0.5) to carry it.
    scene::Mesh plane = scene::make_plane({0.0f, 0.0f, 0.0f}, {40.0f, 40.0f}, 80);
    auto t = flat_skin_scene(g, plane, spp);
    const render::CameraDesc cam = flat_skin_camera();
    // Mean over the skin pixels (about 3000) of 16 stratified rays each: every ray's value lies
    // in [0, albedo L], so the mean's standard deviation is at most albedo L / (2 sqrt(48000)),
    // 0.23% of albedo L; 1% of albedo L is over 4 sigma (confidence above 99.99%).
    for (float density : {0.5f, 2.0f}) {
        t->scene.occlusion = {render::OcclusionMode::Volumetric, density, true};
        render::Renderer r(ctx(), t->scene, t->quality);
        const SkinStats s = skin_pixels(r.render(cam));
        ASSERT_GT(s.pixels, uint64_t(cam.width) * cam.height * 9 / 10);
        const double want = albedo * L * skin_irradiance_fraction(density);
        std::printf("skin: spp %u density %.1f rendered %.5f closed form %.5f\n", spp, double(density),
                    s.mean, want);
        EXPECT_NEAR(s.mean, want, 0.01 * albedo * L) << "density " << density;
    }
}

INSTANTIATE_TEST_SUITE_P(Spp, SkinShading, ::testing::Values(1u, 4u));

} // namespace
} // namespace fg::test
