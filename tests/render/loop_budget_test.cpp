// lavapipe's loop limiter (render_layout.h, kGatherRaysPerDispatch): gallivm stops every loop of
// an invocation once 65535 iterations of all its loops together are spent. Gathers of any ray
// count must still trace every ray (they are split over dispatches), and work the limiter would
// cut short must be refused, never rendered wrong.
#include "core/error.h"
#include "image/environment.h"
#include "render/render_fixture.h"
#include "render/scene_to_render.h"
#include "scene/default_scene.h"
#include "scene/overrides.h"
#include "scene/procedural_skin.h"

#include <string>

namespace fg::test {
namespace {

class LoopBudget : public GpuTest {};

// The built-in furball at 1 spp and a small resolution ("WxH"), ready to render.
struct SmallFurball {
    std::unique_ptr<render::RenderSetup> setup;
    render::CameraDesc cam;
};

SmallFurball small_furball(const char* resolution) {
    scene::Scene sc = scene::default_scene();
    scene::apply_override(sc, "spp", "1");
    scene::apply_override(sc, "resolution", resolution);
    return {render::make_render_setup(sc), render::camera_for_frame(sc, sc.camera.first_frame)};
}

TEST_F(LoopBudget, GathersOfManyRaysTraceEveryRay) {
    const SmallFurball fb = small_furball("40x30");
    for (bool cache : {true, false}) {
        render::Quality q = fb.setup->quality;
        q.use_cache = cache;
        q.diffuse_rays = 1024;
        q.specular_rays = 1024;
        render::Renderer r(ctx(), fb.setup->scene, q);
        const render::Frame f = r.render(fb.cam);
        const gpu::RenderCounters& c = f.stats.counters;
        const uint64_t lobes = cache ? c.diffuse_gathered + c.specular_gathered : 2 * c.hair_samples;
        ASSERT_GT(lobes, 1000u);
        const uint64_t expected = lobes * 1024, got = c.gather_rays + c.skipped_rays;
        // Every ray is traced or skipped (too opaque) unless its lobe weight is exactly 0: a
        // sample on the lobe's edge, a few in ten million. In one dispatch, 1024 rays per lobe
        // ran out of the budget: 61-71% of the rays were traced and the rest silently dropped.
        EXPECT_LE(got, expected);
        EXPECT_GE(double(got), 0.99999 * double(expected)) << (cache ? "cache" : "reference");
        EXPECT_EQ(c.truncated_invocations, 0u);
    }
}

// Expects render() to refuse the frame for the loop budget.
void expect_refused(vk::Context& ctx, const render::RenderScene& scene, const render::Quality& q,
                    const render::CameraDesc& cam, const char* what) {
    render::Renderer r(ctx, scene, q);
    try {
        (void)r.render(cam);
        ADD_FAILURE() << what << ": a frame past the loop budget was returned";
    } catch (const DeviceError& e) {
        EXPECT_NE(std::string(e.what()).find("loop budget"), std::string::npos) << e.what();
    }
}

TEST_F(LoopBudget, GathersPastTheBudgetInOneDispatchAreRefused) {
    if (ctx().info().type != VK_PHYSICAL_DEVICE_TYPE_CPU)
        GTEST_SKIP() << "the loop limiter is lavapipe's; " << ctx().info().name << " has none";
    // What every gather of more than about 300 rays per lobe did before the split: all 2048 rays
    // in one dispatch. The cache's gather and the reference's must both be caught.
    const SmallFurball fb = small_furball("20x15");
    for (bool cache : {true, false}) {
        render::Quality q = fb.setup->quality;
        q.use_cache = cache;
        q.diffuse_rays = 2048;
        q.specular_rays = 2048;
        q.gather_rays_per_dispatch = 2048;
        expect_refused(ctx(), fb.setup->scene, q, fb.cam, cache ? "cache gather" : "reference gather");
    }
}

TEST_F(LoopBudget, AStrandOverThousandsOfPixelsAtHighSppIsRefused) {
    if (ctx().info().type != VK_PHYSICAL_DEVICE_TYPE_CPU)
        GTEST_SKIP() << "the loop limiter is lavapipe's; " << ctx().info().name << " has none";
    // One thick segment across the view at 256 spp: about 3,000 pixels times 256 samples, far
    // more loop iterations than the budget, so hair visibility would draw it incompletely.
    scene::Groom g = straight_strand({-1.8f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 3.6f, 1.0f, 2);
    auto t = make_test_scene(g, std::nullopt, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f);
    t->quality.spp = 256;
    t->quality.diffuse_rays = 4;
    t->quality.specular_rays = 4;
    const render::CameraDesc cam = look_at({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 64, 48);
    expect_refused(ctx(), t->scene, t->quality, cam, "hair visibility");
    t->quality.spp = 1; // the same strand at 1 spp fits
    render::Renderer r(ctx(), t->scene, t->quality);
    EXPECT_GT(r.render(cam).stats.counters.hair_samples, 500u);
}

TEST_F(LoopBudget, SkinRaysPastTheBudgetAreAllTraced) {
    // A bare skin plane, 1 spp, 65536 skin rays per pixel: in one loop that is several loop
    // iterations per ray even on a two-triangle BVH, far past 65535 (it traced 8,190 of them
    // per pixel before skin shading was split over dispatches too).
    scene::Groom g = straight_strand({900.0f, 0.0f, 900.0f}, {0.0f, 1.0f, 0.0f}, 0.1f, 0.01f, 4);
    scene::Mesh plane = scene::make_plane({0.0f, 0.0f, 0.0f}, {40.0f, 40.0f}, 1);
    auto t = make_test_scene(g, plane, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f);
    t->quality.spp = 1;
    t->quality.skin_rays = 65536;
    const render::CameraDesc cam = look_at({0.0f, 3.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 4, 4);
    render::Renderer r(ctx(), t->scene, t->quality);
    const render::Frame f = r.render(cam);
    EXPECT_EQ(f.stats.counters.skin_samples, 16u);
    EXPECT_EQ(f.stats.counters.skin_shading_rays, 16u * 65536u);
    EXPECT_EQ(f.stats.counters.truncated_invocations, 0u);
    // Bare skin under a constant environment of 1: every pixel is the albedo.
    for (const gpu::PixelOut& p : f.pixels) EXPECT_NEAR(p.beauty.r, t->scene.skin_albedo.r, 1e-4);
}

} // namespace
} // namespace fg::test
