// The per-strand shading cache (docs/model.md 1.6) through real renders: continuity as the density
// crosses a power of two, population on demand only, and skipping the work a scene lacks.
#include "image/environment.h"
#include "render/render_fixture.h"

#include <cmath>
#include <cstdio>

namespace fg::test {
namespace {

using render::CameraDesc;
using render::Frame;

class CacheRender : public GpuTest {};

CameraDesc front_camera(uint32_t w, uint32_t h) {
    CameraDesc c;
    c.eye = {0.0f, 0.0f, 4.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    c.fov_y_degrees = 25.0f;
    c.width = w;
    c.height = h;
    return c;
}

// Two curved strands under a sky: diffuse and specular cache values vary along them, so the
// cache levels produce visibly different images.
scene::Groom curved_strands() {
    scene::Groom g;
    g.strand_offsets = {0};
    for (int s = 0; s < 2; ++s) {
        for (int i = 0; i < 24; ++i) {
            const float u = float(i) / 23.0f;
            g.points.push_back({-0.6f + 0.5f * float(s) + 0.6f * u, -0.7f + 1.4f * u,
                                0.4f * std::sin(5.0f * u + float(s))});
            g.radii.push_back(0.03f);
        }
        g.strand_offsets.push_back(uint32_t(g.points.size()));
    }
    return g;
}

double max_beauty_difference(const Frame& a, const Frame& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c)
            m = std::max(m, std::abs(double(a.pixels[i].beauty[c]) - double(b.pixels[i].beauty[c])));
    return m;
}

// As n = length / density crosses 2^k the level doubles (N = 4 -> 8) but the blend fraction
// goes 1 -> 0 with it, so both sides show C_4: the image moves continuously. Bound: a density
// change of 2 delta moves the blend by about 2 delta / ln 2 and so the image by that times the
// gap between levels G = max |I(N = 8, f = 1) - I(N = 4, f = 1)|; we allow 4 delta G. The gap
// itself must be large, or the test would prove nothing.
TEST_F(CacheRender, DensityAcrossAPowerOfTwoIsContinuous) {
    auto t = make_test_scene(curved_strands(), std::nullopt, image::sky_environment(), 1.5f,
                             {0.0f, 0.0f, 1.0f});
    t->quality.diffuse_rays = 32;
    t->quality.specular_rays = 32;
    t->quality.cache.min_points = 1.0f;
    t->quality.cache.max_points = 64.0f;
    const CameraDesc cam = front_camera(96, 96);
    const render::Camera camera = render::Camera::from(cam);
    // One density for both lobes; strand 0's length decides where n crosses 4.
    const auto pts = std::span(t->hair.points).subspan(0, t->hair.strand_offsets[1]);
    const float length = render::strand_screen_extent(pts, camera, 1e-5f).length_px;
    ASSERT_GT(length, 40.0f);
    auto render_at = [&](float n) {
        t->quality.cache.diffuse_density_px = length / n;
        t->quality.cache.specular_density_px = length / n;
        render::Renderer r(ctx(), t->scene, t->quality);
        return r.render(cam);
    };
    const double delta = 1e-3;
    const Frame below = render_at(float(4.0 * (1.0 - delta)));
    const Frame above = render_at(float(4.0 * (1.0 + delta)));
    const Frame level4 = render_at(4.0f * 1.999f);  // N = 8, f ~ 1: C_8 ... almost
    const Frame level2 = render_at(2.0f * 1.999f);  // N = 4, f ~ 1
    const double jump = max_beauty_difference(below, above);
    const double gap = max_beauty_difference(level4, level2);
    std::printf("cache continuity: jump %.3g across n = 4 (delta %.0e), level gap %.3g\n", jump,
                delta, gap);
    EXPECT_GT(gap, 0.01) << "the levels should differ visibly on this scene";
    EXPECT_LE(jump, 4.0 * delta * gap + 1e-5);
}

// Only entries that bracket a visible sample are ever gathered: a strand off screen gets no
// tile at all, and one hidden behind skin gets a tile but no gather.
TEST_F(CacheRender, OnlyVisibleStrandsAreGathered) {
    scene::Groom g = straight_strand({-0.2f, -0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.03f); // seen
    append_groom(g, straight_strand({30.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.03f)); // off screen
    append_groom(g, straight_strand({0.4f, -0.5f, -1.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.03f)); // hidden
    // An opaque skin card in front of the third strand only.
    scene::Mesh card;
    card.source = "card";
    card.positions = {{0.25f, -0.8f, -0.5f}, {0.7f, -0.8f, -0.5f}, {0.7f, 0.8f, -0.5f}, {0.25f, 0.8f, -0.5f}};
    card.normals.assign(4, {0.0f, 0.0f, 1.0f});
    card.triangles = {{0, 1, 2}, {0, 2, 3}};
    auto t = make_test_scene(g, card, image::sky_environment(), 1.0f);
    const CameraDesc cam = front_camera(96, 96);
    render::Renderer r(ctx(), t->scene, t->quality);
    const Frame f = r.render(cam);
    const auto& s = f.stats;
    EXPECT_EQ(s.culled_strands, 1u);
    // Entries of the visible strand: N_d + 1 and N_s + 1 from its own screen length.
    const render::Camera camera = render::Camera::from(cam);
    const auto pts = std::span(t->hair.points).subspan(0, t->hair.strand_offsets[1]);
    const float len = render::strand_screen_extent(pts, camera, 1e-5f).length_px;
    const auto& c = t->quality.cache;
    const uint32_t visible_entries =
        render::cache_level(len, c.diffuse_density_px, c.min_points, c.max_points).n + 1 +
        render::cache_level(len, c.specular_density_px, c.min_points, c.max_points).n + 1;
    EXPECT_GT(s.requested_entries, 0u);
    EXPECT_LE(s.requested_entries, visible_entries);
    EXPECT_GT(s.diffuse_entries + s.specular_entries, visible_entries) << "the hidden strand has a tile";
    EXPECT_EQ(s.counters.diffuse_gathered + s.counters.specular_gathered, s.requested_entries);
    EXPECT_GT(s.counters.skin_samples, 0u);
}

// What a scene does not need is not done, and the counts show it.
TEST_F(CacheRender, SkippedWorkShowsInTheCounts) {
    scene::Groom g = straight_strand({0.0f, -0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 1.0f, 0.03f);
    auto t = make_test_scene(g, std::nullopt, image::constant_environment({1.0f, 1.0f, 1.0f}), 1.0f);
    const CameraDesc cam = front_camera(64, 64);
    {
        render::Renderer r(ctx(), t->scene, t->quality);
        const Frame f = r.render(cam);
        EXPECT_FALSE(f.stats.skin_pass) << "no skin: no skin passes";
        EXPECT_EQ(f.stats.counters.skin_samples, 0u);
        EXPECT_TRUE(f.stats.specular);
        EXPECT_GT(f.stats.specular_entries, 0u);
        // Volumetric occlusion with no skin and no hair BVH: rays need no tracing at all.
        EXPECT_EQ(f.stats.counters.gather_rays, 0u);
    }
    {
        t->quality.specular_rays = 0;
        render::Renderer r(ctx(), t->scene, t->quality);
        const Frame f = r.render(cam);
        EXPECT_FALSE(f.stats.specular);
        EXPECT_EQ(f.stats.specular_entries, 0u) << "no specular rays: no specular cache";
        EXPECT_EQ(f.stats.counters.specular_gathered, 0u);
    }
    {
        t->quality.use_cache = false;
        render::Renderer r(ctx(), t->scene, t->quality);
        const Frame f = r.render(cam);
        EXPECT_FALSE(f.stats.gather_pass);
        EXPECT_EQ(f.stats.diffuse_entries + f.stats.specular_entries, 0u);
    }
}

} // namespace
} // namespace fg::test
