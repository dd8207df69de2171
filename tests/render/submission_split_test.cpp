// The chunked passes (gathers, skin shading: renderer.cpp, chunked) size their submissions by
// the time they measure, so where a frame's work is split varies from run to run and machine to
// machine. Each item's result depends on that item alone: any split must give the same image
// and the same counters to the bit. Submission time 0 makes every chunk after the first the
// smallest (4096 items); 10^9 s makes the second chunk take the rest.
#include "render/render_fixture.h"

#include <cstring>

namespace fg::test {
namespace {

class SubmissionSplit : public GpuTest {};

// The built-in furball (skin, auto layer) at 160x120, 4 spp, 8 rays per lobe: about 10^5 cache
// entries and as many reference samples, many times the smallest chunk.
ReadyScene small_furball() {
    ReadyScene fb = default_scene_with({{"resolution", "160x120"}});
    fb.setup->quality.diffuse_rays = 8;
    fb.setup->quality.specular_rays = 8;
    return fb;
}

// The same counters and pixels to the bit; `many` in more submissions than `few`.
void expect_same_frame(const render::Frame& many, const render::Frame& few, uint32_t more) {
    EXPECT_GE(many.stats.submissions, few.stats.submissions + more)
        << "the split did not vary: " << many.stats.submissions << " and " << few.stats.submissions << " submissions";
    EXPECT_EQ(std::memcmp(&many.stats.counters, &few.stats.counters, sizeof(gpu::RenderCounters)), 0)
        << "counters differ";
    expect_same_pixels(many, few);
}

render::Frame render_split(vk::Context& ctx, const ReadyScene& fb, bool cache, double seconds) {
    render::Quality q = fb.setup->quality;
    q.use_cache = cache;
    q.submission_seconds = seconds;
    render::Renderer r(ctx, fb.setup->scene, q);
    return r.render(fb.cam);
}

TEST_F(SubmissionSplit, AnySplitGivesTheSameFrame) {
    const ReadyScene fb = small_furball();
    for (bool cache : {true, false}) {
        SCOPED_TRACE(cache ? "cache" : "reference");
        const render::Frame many = render_split(ctx(), fb, cache, 0.0);
        const render::Frame few = render_split(ctx(), fb, cache, 1e9);
        EXPECT_GT(many.stats.counters.hair_samples, 10000u);
        EXPECT_EQ(many.stats.requested_entries, few.stats.requested_entries);
        expect_same_frame(many, few, 10);
    }
}

TEST_F(SubmissionSplit, SkinShadingSplitAnyWayGivesTheSameFrame) {
    // A bare skin plane filling a 300x256 view at 1 spp: 76,800 skin samples, past skin
    // shading's first chunk (65536), so the two settings split it differently.
    auto t = bare_skin_plane(image::constant_environment({1.0f, 0.8f, 0.6f}));
    const render::CameraDesc cam = look_at({0.0f, 3.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f, 300, 256);
    auto frame = [&](double seconds) {
        render::Quality q = t->quality;
        q.submission_seconds = seconds;
        render::Renderer r(ctx(), t->scene, q);
        return r.render(cam);
    };
    const render::Frame many = frame(0.0), few = frame(1e9);
    EXPECT_EQ(many.stats.counters.skin_samples, 300u * 256u);
    expect_same_frame(many, few, 2);
}

} // namespace
} // namespace fg::test
