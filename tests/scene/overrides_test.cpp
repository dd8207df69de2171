// Command-line overrides of the render settings: each key sets its field, with the scene file's
// limits, and errors name the flag.
#include "core/error.h"
#include "scene/overrides.h"
#include "scene/settings_schema.h"
#include "scene_test_util.h"
#include "session/command_flags.h"

#include <gtest/gtest.h>

namespace fg::test {
namespace {

using namespace fg::scene;

TEST(Overrides, EachKeySetsItsSetting) {
    Scene s;
    apply_override(s, "spp", "16");
    apply_override(s, "diffuse-rays", "0");
    apply_override(s, "specular-rays", "12");
    apply_override(s, "diffuse-density", "2.5");
    apply_override(s, "specular-density", "0.75");
    apply_override(s, "max-points", "256");
    apply_override(s, "min-points", "8");
    apply_override(s, "cache", "off");
    apply_override(s, "occlusion", "raytraced");
    apply_override(s, "lobes", "kajiya-kay");
    apply_override(s, "resolution", "1920x1080");
    EXPECT_EQ(s.render.spp, 16u);
    EXPECT_EQ(s.render.diffuse_rays, 0u);
    EXPECT_EQ(s.render.specular_rays, 12u);
    EXPECT_EQ(s.render.diffuse_density, 2.5f);
    EXPECT_EQ(s.render.specular_density, 0.75f);
    EXPECT_EQ(s.render.min_points, 8u);
    EXPECT_EQ(s.render.max_points, 256u);
    EXPECT_FALSE(s.render.cache);
    EXPECT_EQ(s.occlusion.mode, OcclusionMode::Raytraced);
    EXPECT_EQ(s.hair.model, LobeModel::KajiyaKay);
    EXPECT_EQ(s.camera.resolution, glm::uvec2(1920, 1080));
    apply_override(s, "cache", "on");
    apply_override(s, "occlusion", "none");
    apply_override(s, "lobes", "cone-shell");
    EXPECT_TRUE(s.render.cache);
    EXPECT_EQ(s.occlusion.mode, OcclusionMode::None);
    EXPECT_EQ(s.hair.model, LobeModel::ConeShell);
    apply_override(s, "density", "1.5");
    EXPECT_FALSE(s.occlusion.density_auto);
    EXPECT_EQ(s.occlusion.density, 1.5f);
    apply_override(s, "density", "auto");
    apply_override(s, "density-scale", "0.5");
    EXPECT_TRUE(s.occlusion.density_auto);
    EXPECT_EQ(s.occlusion.density_scale, 0.5f);
    apply_override(s, "near-distance", "0.25");
    EXPECT_EQ(s.occlusion.near_distance, 0.25f);
    EXPECT_EQ(s.occlusion.layer, LayerKind::Grid);
    apply_override(s, "layer", "column");
    EXPECT_EQ(s.occlusion.layer, LayerKind::Column);
    EXPECT_EQ(override_keys().size(), 16u); // "children": tests/scene/child_strands_test.cpp
}

TEST(Overrides, BadValuesAreInputErrorsNamingTheFlag) {
    Scene s;
    auto bad = [&](const char* key, const char* value, std::initializer_list<std::string> parts) {
        return throws_input_error([&] { apply_override(s, key, value); }, parts);
    };
    EXPECT_TRUE(bad("spp", "0", {"--spp: must be an integer in [1, 256], got '0'"}));
    EXPECT_TRUE(bad("spp", "3", {"--spp: must be a square number"}));
    EXPECT_TRUE(bad("spp", "4x", {"--spp", "got '4x'"}));
    EXPECT_TRUE(bad("spp", "", {"--spp"}));
    EXPECT_TRUE(bad("diffuse-rays", "-3", {"--diffuse-rays"}));
    EXPECT_TRUE(bad("diffuse-rays", "99999", {"--diffuse-rays", "4096"}));
    EXPECT_TRUE(bad("diffuse-density", "nan", {"--diffuse-density: must be a number in (0, 100000]"}));
    EXPECT_TRUE(bad("specular-density", "0", {"--specular-density"}));
    EXPECT_TRUE(bad("min-points", "100", {"--min-points: must not exceed max-points (64)"}));
    EXPECT_TRUE(bad("max-points", "1", {"--max-points: must not be below min-points (2)"}));
    EXPECT_TRUE(bad("cache", "maybe", {"--cache: must be on or off, got 'maybe'"}));
    EXPECT_TRUE(bad("occlusion", "fast", {"--occlusion: must be volumetric, raytraced or none"}));
    EXPECT_TRUE(bad("lobes", "phong", {"--lobes"}));
    EXPECT_TRUE(bad("density", "thick", {"--density: must be a number in [0, 1e+06], got 'thick'"}));
    EXPECT_TRUE(bad("resolution", "640", {"--resolution: must be WIDTHxHEIGHT"}));
    EXPECT_TRUE(bad("resolution", "0x480", {"--resolution"}));
    EXPECT_TRUE(bad("resolution", "640x16385", {"--resolution"}));
    EXPECT_TRUE(bad("resolution", "640x480x2", {"--resolution"}));
    EXPECT_TRUE(bad("sp", "4", {"--sp: unknown render setting; did you mean 'spp'?"}));
    // Nothing changed on failure.
    EXPECT_EQ(s.render.spp, 4u);
    EXPECT_EQ(s.camera.resolution, glm::uvec2(640, 480));
    EXPECT_TRUE(s.occlusion.density_auto);
}

// A value given as itself (the viewer's keys) meets the text's checks, in the same words.
TEST(Overrides, DirectValuesHaveTheCommandLinesChecks) {
    Scene s;
    const Setting& spp = *find_flag("spp");
    const Setting& density = *find_flag("diffuse-density");
    auto bad = [&](const Setting& setting, SettingValue v, std::initializer_list<std::string> parts) {
        return throws_input_error([&] { set_setting(s, setting, v); }, parts);
    };
    EXPECT_TRUE(bad(spp, 289u, {"--spp: must be an integer in [1, 256], got '289'"}));
    EXPECT_TRUE(bad(spp, 3u, {"--spp: must be a square number"}));
    EXPECT_TRUE(bad(density, 0.0f, {"--diffuse-density: must be a number in (0, 100000], got '0'"}));
    EXPECT_EQ(s.render.spp, 4u);
    EXPECT_EQ(s.render.diffuse_density, 2.0f);
    set_setting(s, spp, 9u);
    set_setting(s, density, 1.0f / 3.0f);
    set_setting(s, *find_flag("cache"), false);
    set_setting(s, *find_flag("lobes"), ChoiceName{"kajiya-kay", int(LobeModel::KajiyaKay)});
    EXPECT_EQ(s.render.spp, 9u);
    EXPECT_EQ(s.render.diffuse_density, 1.0f / 3.0f); // exactly: no text in between
    EXPECT_FALSE(s.render.cache);
    EXPECT_EQ(s.hair.model, LobeModel::KajiyaKay);
    set_setting(s, *find_flag("density-scale"), 2.0f); // the density is auto: allowed
    EXPECT_EQ(s.occlusion.density_scale, 2.0f);
    apply_override(s, "density", "1.5");
    EXPECT_TRUE(bad(*find_flag("density-scale"), 3.0f, {"--density-scale: scales the auto density"}));
    EXPECT_EQ(s.occlusion.density_scale, 2.0f);
}

// `furgather render` and `furgather view` read these flags in one place (session/command_flags.h):
// the mode options and every setting of the table with a flag, a switch without a value.
TEST(Overrides, TheCommandsShareEverySettingsFlag) {
    const std::vector<std::string> args = {"--cull-rays", "--spp", "16", "--skin-rays", "8",
                                           "--reference", "--size", "64x48", "scene.json"};
    session::ModeOptions mode;
    session::Overrides overrides;
    std::vector<std::size_t> read; // where each shared flag started
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::size_t at = i;
        if (session::read_shared_flag(args, i, mode, overrides)) read.push_back(at);
        else ++i; // --size's value, then the scene
    }
    EXPECT_EQ(read, (std::vector<std::size_t>{0, 1, 3, 5}));
    EXPECT_EQ(overrides, (session::Overrides{{"cull-rays", "on"}, {"spp", "16"}}));
    EXPECT_TRUE(mode.reference);
    EXPECT_EQ(mode.skin_rays, 8u);
    EXPECT_EQ(mode.reference_rays, 256u);

    // Every flag of the settings table, with a value unless it is a switch.
    for (const Setting& s : settings()) {
        if (s.flag.empty()) continue;
        const bool is_switch = s.type == SettingType::Switch;
        const std::vector<std::string> one = {"--" + std::string(s.flag), "v"};
        session::Overrides got;
        std::size_t i = 0;
        EXPECT_TRUE(session::read_shared_flag(one, i, mode, got)) << s.flag;
        EXPECT_EQ(i, is_switch ? 0u : 1u) << s.flag;
        EXPECT_EQ(got, (session::Overrides{{std::string(s.flag), is_switch ? "on" : "v"}}));
    }
    std::size_t i = 0;
    session::Overrides got;
    EXPECT_THROW(session::read_shared_flag({"--spp"}, i, mode, got), UsageError);
    EXPECT_THROW(session::read_shared_flag({"--reference-rays", "0"}, i, mode, got), UsageError);
}

} // namespace
} // namespace fg::test
