// The settings table against itself: every setting's value as the table writes it reads back
// through the command line and the scene file to the same value (the viewer's keys and the
// usage text depend on that), and the rules hold on both paths.
#include "scene/overrides.h"
#include "scene/scene_json.h"
#include "scene/settings_schema.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

namespace fg::test {
namespace {

using namespace fg::scene;

// A scene whose every table setting differs from its default where the type allows.
Scene changed_scene() {
    Scene s;
    s.hair.kd = {0.1f, 0.2f, 0.3f};
    s.hair.model = LobeModel::KajiyaKay;
    s.hair.diffuse_theta_min = 10;
    s.hair.specular_shift = -4.5f;
    s.occlusion.mode = OcclusionMode::Raytraced;
    s.occlusion.density_auto = false;
    s.occlusion.density = 1.5f;
    s.render.spp = 9;
    s.render.diffuse_density = 3.25f;
    s.render.min_points = 4;
    s.render.cache = false;
    s.render.cull_rays = true;
    s.render.diffuse_rays = 7;
    s.render.specular_rays = 0;
    s.render.specular_density = 0.5f;
    s.render.max_points = 33;
    s.hair.ks = {0.5f, 0.25f, 0.125f};
    s.hair.diffuse_importance = false;
    s.hair.specular_half_width = 12.5f;
    s.hair.specular_importance = true;
    s.hair.kajiya_kay_exponent = 80;
    s.hair.diffuse_theta_max = 170;
    s.skin_material.albedo = {0.25f, 0.5f, 0.75f};
    s.occlusion.density_scale = 0.5f; // read alone, on a default (auto) scene
    s.occlusion.thickness = 0.25f;
    s.occlusion.skin = false;
    s.environment.kind = EnvironmentKind::Constant;
    s.environment.intensity = 2;
    s.environment.rotation_degrees = 90;
    s.camera.resolution = {320, 200};
    return s;
}

TEST(SettingsSchema, EveryFlagReadsBackWhatTheTableWrites) {
    const Scene want = changed_scene();
    for (const Setting& s : settings()) {
        if (s.flag.empty() || !s.ref) continue;
        Scene got;
        apply_override(got, s.flag, value_text(s, want, Via::Cli));
        // Compared as the scene file writes them: the other path's text, so that a fault in
        // one way of writing values cannot hide itself on both sides.
        EXPECT_EQ(value_text(s, got, Via::Json), value_text(s, want, Via::Json)) << s.flag;
    }
}

TEST(SettingsSchema, EverySceneFileFieldReadsBackWhatTheTableWrites) {
    const Scene want = changed_scene();
    for (const Setting& s : settings()) {
        if (s.key.empty() || !s.ref) continue;
        // A field a rule refuses on its own (color without type "constant"): RulesHoldOnBothPaths.
        if (s.refuse && !s.refuse(Scene{}, Via::Json).empty()) continue;
        // {"render": {"spp": 9}}, {"hair_material": {"diffuse": {"theta_min": 10}}}
        std::string field = value_text(s, want, Via::Json);
        if (s.type == SettingType::Choice || field == "auto") field = "\"" + field + "\"";
        std::string key(s.key), json = field;
        for (std::size_t dot; (dot = key.rfind('.')) != std::string::npos; key.resize(dot))
            json = "{\"" + key.substr(dot + 1) + "\": " + json + "}";
        json = "{\"" + key + "\": " + json + "}";
        const std::string doc = "{\"furgather_scene\": 1, \"camera\": {\"eye\": [0, 0, 5], "
                                "\"target\": [0, 0, 0]}, \"" + std::string(s.section) + "\": " + json + "}";
        const Scene got = parse_scene_description(doc, ".", "t.json");
        EXPECT_EQ(value_text(s, got, Via::Cli), value_text(s, want, Via::Cli)) << doc;
    }
}

TEST(SettingsSchema, RulesHoldOnBothPaths) {
    Scene s;
    EXPECT_TRUE(throws_input_error([&] { apply_override(s, "min-points", "65"); },
                                   {"--min-points: must not exceed max-points (64), got '65'"}));
    apply_override(s, "max-points", "8");
    EXPECT_TRUE(throws_input_error([&] { apply_override(s, "max-points", "1"); },
                                   {"--max-points: must not be below min-points (2), got '1'"}));
    EXPECT_EQ(s.render.max_points, 8u); // the refused value was put back
    EXPECT_TRUE(throws_input_error([&] { apply_override(s, "spp", "8"); }, {"--spp: must be a square"}));
    EXPECT_EQ(s.render.spp, 4u);
    auto file = [](const std::string& section) {
        return "{\"furgather_scene\": 1, \"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0]}, " +
               section + "}";
    };
    EXPECT_TRUE(throws_input_error(
        [&] { parse_scene_description(file("\"render\": {\"max_points\": 1}"), ".", "t.json"); },
        {"t.json: render.min_points: must not exceed max_points (1)"}));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse_scene_description(file("\"hair_material\": {\"diffuse\": {\"theta_min\": 90, \"theta_max\": 45}}"),
                                    ".", "t.json");
        },
        {"t.json: hair_material.diffuse.theta_min: must not exceed theta_max (45)"}));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse_scene_description(file("\"occlusion\": {\"density\": 2, \"density_scale\": 2}"), ".", "t.json");
        },
        {"t.json: occlusion.density_scale: scales the auto density only"}));
    EXPECT_TRUE(throws_input_error(
        [&] { parse_scene_description(file("\"environment\": {\"color\": [1, 1, 1]}"), ".", "t.json"); },
        {"t.json: environment.color: only an environment of type 'constant' has a color"}));
}

} // namespace
} // namespace fg::test
