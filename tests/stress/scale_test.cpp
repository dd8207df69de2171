// Scale and precision (issue 6): the same furball rendered at scales 1e-3, 1 and 1e4 and
// moved 1e5 units from the origin gives the same image, and a flat skin lit by a constant
// environment shades uniformly (no self-shadowing acne) at each of those placements. Ray
// offsets scale with the ulp of the hit point (bvh/ray_offset.h), the near plane with the
// camera distance, and the fur layer's heights are normalized, so nothing should depend on
// where the scene sits or how big it is.
#include "image/png_writer.h"
#include "render/frame_image.h"
#include "render/render_fixture.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <span>

namespace fg::test {
namespace {

struct Placement {
    const char* name;
    float scale;
    float offset; // added to x, y and z
};
constexpr Placement kUnit{"scale 1", 1.0f, 0.0f};
constexpr Placement kScales[] = {{"scale 1e-3", 1e-3f, 0.0f}, {"scale 1e4", 1e4f, 0.0f}};
constexpr Placement kOffsets[] = {
    {"offset 1e3", 1.0f, 1e3f}, {"offset 1e4", 1.0f, 1e4f}, {"offset 1e5", 1.0f, 1e5f}};

glm::vec3 place(const Placement& p, glm::vec3 v) { return v * p.scale + glm::vec3(p.offset); }

scene::Mesh placed_mesh(scene::Mesh m, const Placement& p) {
    for (glm::vec3& v : m.positions) v = place(p, v);
    return m;
}

scene::Groom placed_groom(scene::Groom g, const Placement& p) {
    for (glm::vec3& v : g.points) v = place(p, v);
    for (float& r : g.radii) r *= p.scale;
    return g;
}

// The geometry a placement can represent, brought back to the origin exactly (x - offset is
// exact in float for x within a factor 2 of the offset): what the placed scene is, shape for
// shape, once float has rounded its coordinates. At offset 1e5 the grid is 2^-7 = 0.0078 units,
// coarser than a hair's radius, so the image is compared against this geometry, not the ideal.
template <class T>
T representable(T v, const Placement& p) {
    for (auto& x : v) x = (x * p.scale + glm::vec3(p.offset) - glm::vec3(p.offset)) / p.scale;
    return v;
}

render::CameraDesc placed_camera(const Placement& p, glm::vec3 eye, glm::vec3 target, uint32_t size) {
    render::CameraDesc c;
    c.eye = place(p, eye);
    c.target = place(p, target);
    c.fov_y_degrees = 40.0f;
    c.width = c.height = size;
    return c;
}

// FURGATHER_STRESS_IMAGES=<dir>: also writes each placement's image there, to look at.
void maybe_save(const render::Frame& f, const std::string& name) {
    const char* dir = std::getenv("FURGATHER_STRESS_IMAGES");
    if (!dir || !*dir) return;
    std::string file = name;
    for (char& c : file)
        if (c == ' ') c = '_';
    image::write_png(std::string(dir) + "/" + file + ".png", render::frame_to_image(f));
}

double relative_rmse_beauty(const render::Frame& a, const render::Frame& b) {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.pixels[i].beauty[c]) - double(b.pixels[i].beauty[c]);
            num += d * d;
            den += double(b.pixels[i].beauty[c]) * double(b.pixels[i].beauty[c]);
        }
    return std::sqrt(num / den);
}

class ScaleAndPrecision : public GpuTest {
public:
    using GpuTest::ctx;
    render::Frame render_furball(const Placement& p, bool representable_only) {
        scene::Mesh skin = scene::make_sphere({0, 0, 0}, 1.0f, 2);
        scene::GrowParams gp;
        gp.seed = 7;
        gp.count = 300;
        gp.length = 0.5f;
        gp.length_variation = 0.3f;
        gp.points = 8;
        gp.curl_radius = 0.05f;
        gp.curl_turns = 1.0f;
        gp.gravity = 0.5f;
        gp.root_radius = 0.012f;
        gp.tip_radius = 0.004f;
        scene::Groom groom = scene::grow_groom(skin, gp);
        const glm::vec3 eye{0.4f, 0.9f, 4.2f};
        render::CameraDesc cam;
        Placement at = p;
        if (representable_only) { // the origin render of what the placement can hold
            skin.positions = representable(skin.positions, p);
            groom.points = representable(groom.points, p);
            cam = placed_camera({"", 1.0f, 0.0f}, representable(std::vector{eye}, p)[0], {0, 0, 0}, 48);
            at = {"", 1.0f, 0.0f};
        } else {
            cam = placed_camera(p, eye, {0, 0, 0}, 48);
        }
        auto t = make_test_scene(placed_groom(groom, at), placed_mesh(skin, at),
                                 image::sky_environment(), 0.35f * at.scale);
        t->quality.spp = 4;
        t->quality.diffuse_rays = 24;
        t->quality.specular_rays = 12;
        t->quality.skin_rays = 16;
        render::Renderer r(ctx(), t->scene, t->quality);
        return r.render(cam);
    }
};

// Tolerance: the placements differ only by float rounding of coordinates (1e-7 relative) and
// of the quantities derived from them; a sample at a silhouette or a skin ray at a grazing
// tangent may flip, each flip moving one pixel by up to its full value. 1% relative RMSE
// allows a few flips in the 48 x 48 x 4 samples, an order of magnitude below a real
// scale-dependent error (a lost near plane, an offset too small or too large, acne).
// Measured on lavapipe: scale 1e-3 9.4e-3 (the absolute 1/65536 ray offset within 1/32 of the
// origin, bvh/ray_offset.h, is 1.5% of this furball's radius), scale 1e4 2.9e-8.
void ScaleAndPrecision_compare(ScaleAndPrecision& t, std::span<const Placement> placements) {
    const render::Frame base = t.render_furball(kUnit, false);
    for (const Placement& p : placements) {
        const render::Frame placed = t.render_furball(p, false);
        // Against the origin render of the same representable geometry (identical to `base`
        // for the pure scales, up to the scale's own rounding).
        const render::Frame origin = t.render_furball(p, true);
        maybe_save(placed, std::string("furball ") + p.name);
        maybe_save(origin, std::string("furball ") + p.name + " at origin");
        const double e = relative_rmse_beauty(placed, origin);
        const double e_ideal = relative_rmse_beauty(placed, base);
        std::printf("%-11s relative RMSE %.2e against the same geometry at the origin, %.2e "
                    "against the unit scene\n",
                    p.name, e, e_ideal);
        EXPECT_LT(e, 0.01) << p.name;
        if (p.offset == 0.0f) {
            EXPECT_LT(e_ideal, 0.01) << p.name;
        }
        for (std::size_t i = 0; i < placed.pixels.size(); ++i)
            ASSERT_TRUE(std::isfinite(placed.pixels[i].beauty.r)) << p.name << " pixel " << i;
    }
}

TEST_F(ScaleAndPrecision, FurballIsTheSameImageAtScales1em3And1e4) { ScaleAndPrecision_compare(*this, kScales); }

// Away from the origin: against the very same (representable) geometry rendered at the origin.
// This used to drift (1.0e-2 at offset 1e3, 3.7e-2 at 1e4, 5.7e-2 at 1e5): offset_ray_origin
// moves ray origins 256 ulps of their coordinates, 2 units at 1e5, four times this furball's
// fur. The renderer now works relative to the centre of the scene's bounds (renderer.cpp,
// relocate_to_scene_origin), so the placements differ by coordinate rounding only.
TEST_F(ScaleAndPrecision, FurballIsTheSameImageAtOffsets1e3To1e5) { ScaleAndPrecision_compare(*this, kOffsets); }

// A flat skin under a constant environment, nothing above it: every camera-visible skin point
// sees the whole sky, so each skin sample is exactly albedo x L (every gather ray escapes; the
// estimator sums L count times and divides by count). A ray that caught its own surface would
// darken its pixel: acne. Checked on a subdivided plane (rays leaving near triangle edges) seen
// from 20 degrees above it, at every placement.
void check_no_acne(ScaleAndPrecision& test, std::span<const Placement> placements) {
    const glm::vec3 albedo{0.6f, 0.5f, 0.4f}, radiance{1.0f, 0.8f, 0.6f};
    for (const Placement& p : placements) {
        scene::Mesh plane = placed_mesh(scene::make_plane({0, 0, 0}, {4.0f, 4.0f}, 16), p);
        auto t = make_test_scene(scene::Groom{}, plane, image::constant_environment(radiance), 1.0f);
        t->scene.skin_albedo = albedo;
        // Occlusion from the skin only: the volumetric layer would dim bare skin by design.
        t->scene.occlusion = {render::OcclusionMode::None, 0.0f, true};
        t->quality.spp = 4;
        t->quality.skin_rays = 256;
        render::Renderer r(test.ctx(), t->scene, t->quality);
        const glm::vec3 eye{0.0f, 1.0f, 2.75f}; // 20 degrees above the plane
        const render::Frame f = r.render(placed_camera(p, eye, {0.0f, 0.0f, 0.0f}, 32));
        maybe_save(f, std::string("skin ") + p.name);
        std::size_t skin_pixels = 0, dark = 0;
        double worst = 0.0;
        for (const gpu::PixelOut& px : f.pixels) {
            if (px.beauty.a < 1.0f) continue;
            ++skin_pixels;
            for (int c = 0; c < 3; ++c) {
                const double expect = double(albedo[c]) * radiance[c];
                const double rel = std::abs(double(px.beauty[c]) / expect - 1.0);
                worst = std::max(worst, rel);
                if (rel > 1e-5) ++dark;
            }
        }
        std::printf("%-11s %zu skin pixels, worst relative deviation %.2e\n", p.name, skin_pixels, worst);
        EXPECT_GT(skin_pixels, 32u * 32u / 3) << p.name;
        // 1e-5: a sum of 64 equal floats divided by 64 rounds by a few ulps; one lost ray of 64
        // would be 1.6e-2.
        EXPECT_EQ(dark, 0u) << p.name << ": worst " << worst;
    }
}

constexpr Placement kAcneFree[] = {kUnit, {"scale 1e-3", 1e-3f, 0.0f}, {"offset 1e3", 1.0f, 1e3f},
                                   {"offset 1e4", 1.0f, 1e4f}, {"offset 1e5", 1.0f, 1e5f},
                                   {"offset 1e5 x1e4", 1e4f, 1e5f}};
TEST_F(ScaleAndPrecision, FlatSkinHasNoSelfShadowingAcne) { check_no_acne(*this, kAcneFree); }

// The plane through the origin at scale 1e4 (camera 2.9e4 away) used to be black in most skin
// pixels: the skin shading rebuilt its hit point as eye + t dir, whose error follows the camera
// distance (ulp(3e4) = 2e-3), while offset_ray_origin's offset follows the point's own
// coordinates (y = 0: 1/65536 absolute), so rays started below the skin. The point now comes
// from the triangle's vertices and barycentrics (skin_closest_hit_point), exact on this plane.
constexpr Placement kAcne[] = {{"scale 1e4", 1e4f, 0.0f}};
TEST_F(ScaleAndPrecision, FlatSkinThroughTheOriginHasNoAcneAtScale1e4) { check_no_acne(*this, kAcne); }

} // namespace
} // namespace fg::test
