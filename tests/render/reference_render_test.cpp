// The cache against the reference (every sample gathering for itself) on the furball, the
// sketch's Figure 1 scene, at a small size: the cache's interpolation error at the default
// densities must stay under a stated bound.
#include "render/render_fixture.h"
#include "render/scene_to_render.h"
#include "scene/default_scene.h"
#include "scene/overrides.h"

#include <cstdio>

namespace fg::test {
namespace {

class ReferenceRender : public GpuTest {};

TEST_F(ReferenceRender, FurballCacheIsCloseToTheReference) {
    scene::Scene sc = scene::default_scene();
    scene::apply_override(sc, "spp", "1");
    // Densities are pixels per shading point, so a quarter-size image needs a quarter of the
    // density to place the same cache points on each strand as the scene's 640x480 default.
    const float scale = 160.0f / float(sc.camera.resolution.x);
    const float diffuse_density = sc.render.diffuse_density, specular_density = sc.render.specular_density;
    scene::apply_override(sc, "resolution", "160x120");
    auto setup = render::make_render_setup(sc);
    setup->quality.cache.diffuse_density_px = diffuse_density * scale;
    setup->quality.cache.specular_density_px = specular_density * scale;
    const render::CameraDesc cam = render::camera_for_frame(sc, sc.camera.first_frame);

    render::Renderer cached(ctx(), setup->scene, setup->quality);
    const render::Frame c = cached.render(cam);

    render::Quality ref_q = setup->quality;
    ref_q.use_cache = false;
    ref_q.diffuse_rays = 256;
    ref_q.specular_rays = 256;
    render::Renderer reference(ctx(), setup->scene, ref_q);
    const render::Frame r = reference.render(cam);

    const double err = relative_rmse_on_hair(c, r);
    std::printf("furball 160x120: cache (default densities, %u + %u rays) vs reference (256 + 256 "
                "rays per sample): relative RMSE %.4f on hair\n",
                setup->quality.diffuse_rays, setup->quality.specular_rays, err);
    // Measured 0.042 on lavapipe: about 3% is the cache's own 50 + 30 rays per point (0.030
    // with every density halved), the rest linear interpolation of the steep root-to-tip
    // occlusion.
    // At the unscaled density (N/2 = 2 points per strand at this size) it is 0.21.
    EXPECT_LT(err, 0.07);
}

} // namespace
} // namespace fg::test
