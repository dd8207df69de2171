// Frame-to-frame coherence (docs/model.md 1.6): every shading point of a strand uses the strand's
// canonical samples, so a static strand's shading barely moves between frames of a slowly
// moving camera; per-point random rays would flicker at the Monte Carlo noise level.
#include "image/environment.h"
#include "render/render_fixture.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"

#include <cmath>
#include <cstdio>

namespace fg::test {
namespace {

class CoherenceRender : public GpuTest {};

TEST_F(CoherenceRender, CanonicalSamplesKeepStaticStrandsStill) {
    const scene::Mesh ball = scene::make_sphere({0.0f, 0.0f, 0.0f}, 0.5f, 3);
    scene::GrowParams grow;
    grow.count = 1500;
    grow.length = 0.25f;
    grow.points = 8;
    grow.root_radius = 0.006f;
    grow.tip_radius = 0.003f;
    auto t = make_test_scene(scene::grow_groom(ball, grow), ball, image::sky_environment(), 0.25f);
    t->quality.diffuse_rays = 16;
    t->quality.specular_rays = 8;
    t->quality.spp = 4;
    render::CameraDesc a;
    a.eye = {0.0f, 0.3f, 2.5f};
    a.target = {0.0f, 0.0f, 0.0f};
    a.width = 96;
    a.height = 72;
    render::CameraDesc b = a;
    // A move of 2e-5 units shifts the fur by under a thousandth of a pixel. Much larger moves
    // (2e-4: 0.008 px) start to swap which strand a sample sees at strand edges, and that real
    // change of the image (1.8% here) swamps the shading noise this test is about.
    b.eye.x += 2e-5f;
    auto temporal_rmse = [&](bool random) {
        t->quality.random_rays_per_frame = random;
        render::Renderer r(ctx(), t->scene, t->quality);
        const render::Frame f1 = r.render(a, 1);
        const render::Frame f2 = r.render(b, 2);
        return relative_rmse_on_hair(f2, f1);
    };
    const double canonical = temporal_rmse(false);
    const double random = temporal_rmse(true);
    std::printf("temporal noise (relative RMSE between frames on hair): canonical %.4g, "
                "per-point random %.4g, ratio %.1f\n", canonical, random, random / canonical);
    // Measured: canonical 0.18%, per-point random 6.3% (16 + 8 rays). The canonical set leaves
    // only the change the camera move itself makes; require it ten times below the noise.
    EXPECT_GT(random, 0.01);
    EXPECT_LT(canonical * 10.0, random);
}

} // namespace
} // namespace fg::test
