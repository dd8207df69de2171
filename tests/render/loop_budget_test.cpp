// lavapipe's loop limiter (render_layout.h, kGatherRaysPerDispatch): gallivm stops every loop of
// an invocation once 65535 iterations of all its loops together are spent. Gathers of any ray
// count must still trace every ray (they are split over dispatches), and work the limiter would
// cut short must be refused, never rendered wrong.
#include "core/error.h"
#include "image/environment.h"
#include "render/render_fixture.h"

#include <string>

namespace fg::test {
namespace {

class LoopBudget : public GpuTest {};

// The built-in furball at 1 spp and a small resolution ("WxH"), ready to render, with the
// hand-set layer the budgets were sized with: the auto layer skips more rays toward the skin
// (calibrated opaque there), so 2048 rays in one dispatch do not always spend it.
ReadyScene small_furball(const char* resolution) {
    return default_scene_with({{"spp", "1"}, {"resolution", resolution}, {"density", "3"}});
}

// The furball's quality with `rays` per lobe, cached or reference.
render::Quality many_rays(const ReadyScene& fb, bool cache, uint32_t rays) {
    render::Quality q = fb.setup->quality;
    q.use_cache = cache;
    q.diffuse_rays = rays;
    q.specular_rays = rays;
    return q;
}

TEST_F(LoopBudget, GathersOfManyRaysTraceEveryRay) {
    const ReadyScene fb = small_furball("40x30");
    for (bool cache : {true, false}) {
        render::Renderer r(ctx(), fb.setup->scene, many_rays(fb, cache, 1024));
        const render::Frame f = r.render(fb.cam);
        const gpu::RenderCounters& c = f.stats.counters;
        const uint64_t lobes = cache ? c.diffuse_gathered + c.specular_gathered : 2 * c.hair_samples;
        ASSERT_GT(lobes, 1000u);
        const uint64_t expected = lobes * 1024, got = c.gather_rays + c.skipped_rays + c.culled_rays + c.proved_rays;
        // Every ray is traced, skipped (too opaque), culled (proved to miss the skin) or proved to hit it unless its lobe weight is exactly 0: a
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
    const ReadyScene fb = small_furball("20x15");
    // Without the skin's bounding ball, whose culled rays run no traversal loop at all (in one
    // dispatch 2048 rays then stay inside the budget, as the real gathers do with far fewer).
    render::RenderScene scene = fb.setup->scene;
    scene.bound_skin = false;
    for (bool cache : {true, false}) {
        render::Quality q = many_rays(fb, cache, 2048);
        q.gather_rays_per_dispatch = 2048;
        expect_refused(ctx(), scene, q, fb.cam, cache ? "cache gather" : "reference gather");
    }
}

// One thick strand across the view, about 3,000 pixels: along x, or (steep) a diagonal whose
// major axis is y and which runs off the top and bottom of the screen.
struct ThickStrand {
    std::unique_ptr<TestScene> t;
    render::CameraDesc cam = look_at({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 64, 48);
};

ThickStrand thick_strand(uint32_t spp, bool steep = false) {
    const glm::vec3 dir = steep ? glm::normalize(glm::vec3(0.4f, 1.0f, 0.0f)) : glm::vec3(1.0f, 0.0f, 0.0f);
    scene::Groom g = straight_strand(-1.8f * dir, dir, 3.6f, 1.0f, 2);
    ThickStrand s{make_test_scene(g, std::nullopt, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f)};
    s.t->quality.spp = spp;
    s.t->quality.diffuse_rays = 4;
    s.t->quality.specular_rays = 4;
    return s;
}

render::Frame render_with_pieces(vk::Context& ctx, const ThickStrand& s, uint32_t piece_samples) {
    render::Quality q = s.t->quality;
    q.visibility_piece_samples = piece_samples;
    render::Renderer r(ctx, s.t->scene, q);
    return r.render(s.cam);
}

TEST_F(LoopBudget, ASegmentDrawnInPiecesIsTheSegmentDrawnWhole) {
    // At 9 spp the strand's segments each fit one invocation's budget: drawn whole, and cut
    // into pieces of 64 pixel samples (hundreds of pieces, rows and columns both split), every
    // sample must keep the same nearest hit, so the images agree to the bit.
    for (bool steep : {false, true}) {
        const ThickStrand s = thick_strand(9, steep);
        const render::Frame whole = render_with_pieces(ctx(), s, 1u << 30);
        const render::Frame pieces = render_with_pieces(ctx(), s, 64);
        EXPECT_EQ(whole.stats.segments_in_pieces, 0u);
        EXPECT_GE(pieces.stats.segments_in_pieces, 2u); // the refined strand's segments
        EXPECT_GT(pieces.stats.visibility_pieces, 300u);
        EXPECT_GT(whole.stats.counters.hair_samples, 9u * 1000u);
        EXPECT_EQ(pieces.stats.counters.hair_samples, whole.stats.counters.hair_samples);
        expect_same_pixels(whole, pieces);
    }
}

TEST_F(LoopBudget, AStrandOverThousandsOfPixelsAtHighSppIsDrawnInPieces) {
    // At 256 spp the same segment is about 3,000 pixels times 256 samples, far more loop
    // iterations than the budget: drawn whole it would be incomplete (refused, on lavapipe);
    // in pieces it is complete, and any split gives the same image.
    const ThickStrand s = thick_strand(256);
    if (ctx().info().type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
        render::Quality whole = s.t->quality;
        whole.visibility_piece_samples = 1u << 30;
        expect_refused(ctx(), s.t->scene, whole, s.cam, "hair visibility");
    }
    const render::Frame a = render_with_pieces(ctx(), s, gpu::kVisibilityPieceSamples);
    const render::Frame b = render_with_pieces(ctx(), s, 1000);
    EXPECT_EQ(a.stats.counters.truncated_invocations, 0u);
    EXPECT_GE(a.stats.segments_in_pieces, 2u);
    EXPECT_GT(b.stats.visibility_pieces, a.stats.visibility_pieces);
    // 256 times the samples of the same strand at 1 spp, within the edge pixels' share.
    render::Quality one = s.t->quality;
    one.spp = 1;
    render::Renderer r1(ctx(), s.t->scene, one);
    const uint64_t at_one = r1.render(s.cam).stats.counters.hair_samples;
    EXPECT_NEAR(double(a.stats.counters.hair_samples) / 256.0, double(at_one), 0.05 * double(at_one));
    EXPECT_EQ(a.stats.counters.hair_samples, b.stats.counters.hair_samples);
    expect_same_pixels(a, b);
}

TEST_F(LoopBudget, SkinRaysPastTheBudgetAreAllTraced) {
    // A bare skin plane, 1 spp, 65536 skin rays per pixel: in one loop that is several loop
    // iterations per ray even on a two-triangle BVH, far past 65535 (it traced 8,190 of them
    // per pixel before skin shading was split over dispatches too).
    auto t = bare_skin_plane(image::constant_environment({1.0f, 1.0f, 1.0f}));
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
