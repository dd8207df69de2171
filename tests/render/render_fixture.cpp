#include "render/render_fixture.h"

#include "bvh/triangle_bvh.h"
#include "prep/strand_prep.h"
#include "scene/default_scene.h"
#include "scene/overrides.h"
#include "scene/procedural_skin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace fg::test {

ReadyScene default_scene_with(std::initializer_list<std::pair<std::string_view, std::string_view>> overrides) {
    scene::Scene sc = scene::default_scene();
    for (const auto& [key, value] : overrides) scene::apply_override(sc, key, value);
    return {render::make_render_setup(sc), render::camera_for_frame(sc, sc.camera.first_frame)};
}

std::unique_ptr<TestScene> make_test_scene(scene::Groom groom, std::optional<scene::Mesh> skin,
                                           image::Environment env, float thickness,
                                           glm::vec3 fixed_normal) {
    auto t = std::make_unique<TestScene>();
    t->groom = std::move(groom);
    t->skin = std::move(skin);
    t->environment = std::move(env);
    scene::Occlusion occ;
    occ.thickness = thickness;
    std::optional<bvh::Bvh> skin_bvh;
    scene::HairInput in;
    in.groom = &t->groom;
    in.fit_to_skin = false; // the tests place strands exactly, some off the skin on purpose
    if (t->skin) {
        skin_bvh = bvh::build_triangle_bvh(*t->skin);
        in.skin = &*t->skin;
        in.skin_bvh = &*skin_bvh;
    } else {
        occ.normal = scene::OcclusionNormal::Fixed;
        occ.fixed_normal = fixed_normal;
    }
    const scene::PreparedHair prepared = scene::prepare_hair(std::span(&in, 1), occ);
    t->hair = render::hair_arrays(prepared);
    t->layer_thickness = prepared.layer_thickness;
    t->scene.hair = &t->hair;
    t->scene.skin = t->skin ? &*t->skin : nullptr;
    t->scene.environment = &t->environment;
    return t;
}

scene::Groom straight_strand(glm::vec3 root, glm::vec3 dir, float length, float radius,
                             uint32_t points) {
    scene::Groom g;
    g.source = "test strand";
    g.strand_offsets = {0};
    for (uint32_t i = 0; i < points; ++i) {
        g.points.push_back(root + dir * (length * float(i) / float(points - 1)));
        g.radii.push_back(radius);
    }
    g.strand_offsets.push_back(points);
    return g;
}

render::CameraDesc look_at(glm::vec3 eye, glm::vec3 target, float fov_degrees, uint32_t width,
                           uint32_t height) {
    render::CameraDesc c;
    c.eye = eye;
    c.target = target;
    c.fov_y_degrees = fov_degrees;
    c.width = width;
    c.height = height;
    return c;
}

void append_groom(scene::Groom& a, const scene::Groom& b) {
    const uint32_t base = uint32_t(a.points.size());
    a.points.insert(a.points.end(), b.points.begin(), b.points.end());
    a.radii.insert(a.radii.end(), b.radii.begin(), b.radii.end());
    if (a.strand_offsets.empty()) a.strand_offsets.push_back(0);
    for (std::size_t i = 1; i < b.strand_offsets.size(); ++i)
        a.strand_offsets.push_back(base + b.strand_offsets[i]);
}

double mean_over_hair(const render::Frame& f, const std::function<double(const gpu::PixelOut&)>& v,
                      const std::function<bool(uint32_t, uint32_t)>& keep) {
    double sum = 0.0;
    std::size_t n = 0;
    for (uint32_t y = 0; y < f.height; ++y)
        for (uint32_t x = 0; x < f.width; ++x) {
            const gpu::PixelOut& p = f.pixels[y * f.width + x];
            if (p.hair_coverage < 1.0f || (keep && !keep(x, y))) continue;
            sum += v(p);
            ++n;
        }
    return n ? sum / double(n) : std::nan("");
}

double relative_rmse_on_hair(const render::Frame& a, const render::Frame& b) {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const gpu::PixelOut& pa = a.pixels[i];
        const gpu::PixelOut& pb = b.pixels[i];
        if (pa.hair_coverage < 1.0f || pb.hair_coverage < 1.0f) continue;
        for (int c = 0; c < 3; ++c) {
            const double d = double(pa.beauty[c]) - double(pb.beauty[c]);
            num += d * d;
            den += double(pb.beauty[c]) * double(pb.beauty[c]);
        }
    }
    return den > 0.0 ? std::sqrt(num / den) : std::nan("");
}

void expect_same_pixels(const render::Frame& a, const render::Frame& b) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        differ += std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(gpu::PixelOut)) != 0;
    EXPECT_EQ(differ, 0u) << "pixels differ";
}

std::unique_ptr<TestScene> bare_skin_plane(image::Environment env) {
    scene::Groom g = straight_strand({900.0f, 0.0f, 900.0f}, {0.0f, 1.0f, 0.0f}, 0.1f, 0.01f, 4);
    auto t = make_test_scene(g, scene::make_plane({0.0f, 0.0f, 0.0f}, {40.0f, 40.0f}, 1), std::move(env), 1.0f);
    t->quality.spp = 1;
    return t;
}

void check_shortcut_is_exact(vk::Context& ctx, const render::RenderSetup& setup, const render::CameraDesc& cam,
                             const ShortcutSwitch& set, const ShortcutCheck& check) {
    struct Case {
        const char* name;
        render::OcclusionMode mode;
        bool cache;
    } cases[] = {{"volumetric", render::OcclusionMode::Volumetric, true},
                 {"reference", render::OcclusionMode::Volumetric, false},
                 {"raytraced", render::OcclusionMode::Raytraced, true}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        render::Frame frames[2];
        for (int on = 1; on >= 0; --on) {
            render::RenderScene scene = setup.scene;
            scene.occlusion.mode = c.mode;
            render::Quality q = setup.quality;
            q.use_cache = c.cache;
            if (!c.cache) q.diffuse_rays = q.specular_rays = 16;
            set(scene, q, on != 0);
            render::Renderer r(ctx, scene, q);
            frames[on] = r.render(cam);
        }
        const render::Frame &with = frames[1], &without = frames[0];
        ASSERT_EQ(with.pixels.size(), without.pixels.size());
        EXPECT_EQ(std::memcmp(with.pixels.data(), without.pixels.data(), with.pixels.size() * sizeof(gpu::PixelOut)),
                  0);
        check(c.name, c.mode, with.stats.counters, without.stats.counters);
    }
}

} // namespace fg::test
