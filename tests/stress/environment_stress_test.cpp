// Environment maps with NaN, +-Inf, negative and 1e30 texels (issue 6): sanitized on load with
// one warning that counts them, and a render lit by such a map, at the largest intensity the
// scene format allows, holds only finite values inside the physical range (frame_checks.h) in
// every channel: hair, skin, background, both lobes, both occlusion modes.
#include "image/image.h"
#include "render/render_fixture.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"
#include "stress/frame_checks.h"

#include <cmath>
#include <limits>
#include <string>

namespace fg::test {
namespace {

class EnvironmentStress : public GpuTest {};

TEST_F(EnvironmentStress, CorruptTexelsAreSanitizedWithAWarningAndNeverReachTheImage) {
    const float inf = std::numeric_limits<float>::infinity();
    const float bad[] = {std::nanf(""), inf, -inf, -2.0f, 1e30f, -1e30f};
    image::Image map(16, 8);
    std::size_t corrupt = 0;
    for (const char* name : {"R", "G", "B"}) {
        std::vector<float>& v = map.add(name, image::SampleType::Float).values;
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = (i % 3 == 0) ? bad[(i / 3) % 6] : 0.5f + float(i % 5);
    }
    for (std::size_t i = 0; i < map.pixel_count(); ++i) corrupt += (i % 3 == 0) ? 1 : 0;
    const image::Environment env = image::map_environment(map, "corrupt.exr", image::kMaxEnvironmentIntensity, 30.0f);
    ASSERT_EQ(env.warnings.size(), 1u);
    EXPECT_EQ(env.warnings[0].find("warning: corrupt.exr: " + std::to_string(corrupt) + " texels were NaN/Inf/negative/huge"), 0u)
        << env.warnings[0];
    for (const glm::vec4& t : env.texels)
        for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(t[c]) && t[c] >= 0.0f && t[c] <= image::kMaxEnvironmentRadiance);

    scene::Mesh skin = scene::make_sphere({0, 0, 0}, 1.0f, 2);
    scene::GrowParams gp;
    gp.count = 120;
    gp.length = 0.4f;
    gp.points = 6;
    for (render::OcclusionMode mode : {render::OcclusionMode::Volumetric, render::OcclusionMode::Raytraced}) {
        auto t = make_test_scene(scene::grow_groom(skin, gp), skin, env, 0.3f);
        t->scene.occlusion.mode = mode;
        t->scene.hair_material.ks = {0.3f, 0.3f, 0.3f};
        t->quality.spp = 4;
        t->quality.diffuse_rays = 16;
        t->quality.specular_rays = 16;
        t->quality.skin_rays = 16;
        render::Renderer r(ctx(), t->scene, t->quality);
        render::CameraDesc cam;
        cam.eye = {0.0f, 0.6f, 3.2f};
        cam.width = cam.height = 24;
        const render::Frame f = r.render(cam);
        stress::FrameBounds b;
        b.environment_max = env.max_radiance();
        b.kd = t->scene.hair_material.kd;
        b.ks = t->scene.hair_material.ks;
        b.skin_albedo = t->scene.skin_albedo;
        b.strands = uint32_t(t->hair.strand_count());
        b.spp = t->quality.spp;
        for (const std::string& p : stress::check_frame(f, b)) ADD_FAILURE() << p;
        EXPECT_GT(f.stats.counters.hair_samples, 0u);
        EXPECT_GT(f.stats.counters.skin_samples, 0u);
    }
}

} // namespace
} // namespace fg::test
