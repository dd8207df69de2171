// The chunked passes (gathers, skin shading: renderer.cpp, chunked) size their submissions by
// the time they measure, so where a frame's work is split varies from run to run and machine to
// machine. Each item's result depends on that item alone: any split must give the same image,
// the same counters and the same cache to the bit.
#include "render/render_fixture.h"
#include "render/scene_to_render.h"
#include "scene/default_scene.h"
#include "scene/overrides.h"

#include <cstring>

namespace fg::test {
namespace {

class SubmissionSplit : public GpuTest {};

// The built-in furball (skin, auto layer) at 160x120, 4 spp, 8 rays per lobe: about 10^5 cache
// entries and as many reference samples, many times the smallest chunk.
struct SmallFurball {
    std::unique_ptr<render::RenderSetup> setup;
    render::CameraDesc cam;
};

SmallFurball small_furball() {
    scene::Scene sc = scene::default_scene();
    scene::apply_override(sc, "resolution", "160x120");
    SmallFurball fb{render::make_render_setup(sc), render::camera_for_frame(sc, sc.camera.first_frame)};
    fb.setup->quality.diffuse_rays = 8;
    fb.setup->quality.specular_rays = 8;
    return fb;
}

render::Frame render_split(vk::Context& ctx, const SmallFurball& fb, bool cache, double seconds) {
    render::Quality q = fb.setup->quality;
    q.use_cache = cache;
    q.submission_seconds = seconds;
    render::Renderer r(ctx, fb.setup->scene, q);
    return r.render(fb.cam);
}

TEST_F(SubmissionSplit, AnySplitGivesTheSameFrame) {
    const SmallFurball fb = small_furball();
    for (bool cache : {true, false}) {
        SCOPED_TRACE(cache ? "cache" : "reference");
        // 0 s: every chunk after the first is the smallest (4096 items); 10^9 s: the second
        // chunk takes the rest.
        const render::Frame many = render_split(ctx(), fb, cache, 0.0);
        const render::Frame few = render_split(ctx(), fb, cache, 1e9);
        EXPECT_GE(many.stats.submissions, few.stats.submissions + 10) << "the split did not vary: " << many.stats.submissions << " and " << few.stats.submissions << " submissions";
        EXPECT_GT(many.stats.counters.hair_samples, 10000u);
        EXPECT_EQ(many.stats.requested_entries, few.stats.requested_entries);
        EXPECT_EQ(std::memcmp(&many.stats.counters, &few.stats.counters, sizeof(gpu::RenderCounters)), 0)
            << "counters differ";
        ASSERT_EQ(many.pixels.size(), few.pixels.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < many.pixels.size(); ++i)
            differ += std::memcmp(&many.pixels[i], &few.pixels[i], sizeof(gpu::PixelOut)) != 0;
        EXPECT_EQ(differ, 0u) << "pixels differ";
    }
}

} // namespace
} // namespace fg::test
