// The golden comparison catches a real shader bug: the cache-mode furball rendered by the
// product's own render command, in this process, once as shipped (it must pass its golden) and
// once with the gather pass replaced by a variant compiled with FG_PLANTED_BUG_SPECULAR_SIGN
// (shaders/lib/cone_shell.glsl: the specular shell's longitudinal shift with its sign flipped),
// which must break the thresholds, and by a margin: at least two of the four metrics over
// twice their limits. And the other side: a change at the level of float rounding (the camera
// moved by 20 ulps) must pass.
#include "golden/golden_cases.h"

#include "scratch_dir.h"
#include "cli/render_command.h"
#include "image/exr_reader.h"
#include "vk/spirv_registry.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fg::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> words(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> w;
    for (std::string t; in >> t;) w.push_back(t);
    return w;
}

GoldenMetrics render_in_process(const GoldenCase& c, const fs::path& out) {
    std::vector<std::string> args = words(render_args(c));
    args.insert(args.end(), {"-o", out.string()});
    EXPECT_EQ(cli::render_command(args, stdout, stderr), 0);
    return measure(golden_channels(image::read_exr(out), c), image::read_exr(golden_path(c)), c);
}

TEST(GoldenPlantedBug, SpecularSignFlipFailsTheComparison) {
    GoldenCase furball;
    for (const GoldenCase& c : load_golden_cases())
        if (c.name == "furball_cache") furball = c;
    ASSERT_EQ(furball.name, "furball_cache") << "goldens.json lost its furball_cache case";
    ASSERT_TRUE(furball.scene.empty()) << "the built-in furball needs no quoted scene path";
    ScratchDir dir;

    const GoldenMetrics shipped = render_in_process(furball, dir / "shipped.exr");
    EXPECT_TRUE(broken_thresholds(shipped, furball.thresholds).empty())
        << "the shipped shaders must pass: " << describe(shipped);

    GoldenMetrics planted;
    {
        spirv::Substitution bug("gather", spirv_test::find("test_gather_planted_specular_sign"));
        planted = render_in_process(furball, dir / "planted.exr");
    }
    std::cout << "shipped: " << describe(shipped) << "\nplanted bug: " << describe(planted) << "\n";
    EXPECT_FALSE(broken_thresholds(planted, furball.thresholds).empty())
        << "the planted bug passed: " << describe(planted);
    GoldenThresholds doubled = furball.thresholds;
    doubled.relative_rmse *= 2;
    doubled.max_error *= 2;
    doubled.over_fraction *= 2;
    doubled.flip_mean *= 2;
    EXPECT_GE(broken_thresholds(planted, doubled).size(), 2u)
        << "the planted bug is caught without margin: " << describe(planted);
}

// The furball from its scene file with the eye moved by 20 ulps along z: every camera ray starts
// a little elsewhere, as a different compiler's rounding would put it. It must pass the
// thresholds, and must not be bit-identical, or it would show nothing.
TEST(GoldenThresholds, RoundingLevelChangePasses) {
    GoldenCase furball;
    for (const GoldenCase& c : load_golden_cases())
        if (c.name == "furball_cache") furball = c;
    ASSERT_EQ(furball.name, "furball_cache") << "goldens.json lost its furball_cache case";
    ScratchDir dir;
    nlohmann::json scene = nlohmann::json::parse(std::ifstream(fs::path(FURGATHER_SOURCE_DIR) / "scenes/furball.json"));
    float z = scene["camera"]["eye"][2].get<float>();
    for (int i = 0; i < 20; ++i) z = std::nextafter(z, 100.0f);
    scene["camera"]["eye"][2] = z;
    std::ofstream(dir / "nudged.json") << scene.dump();
    GoldenCase nudged = furball;
    nudged.scene = (dir / "nudged.json").string();
    const std::string failed = render_case(nudged, dir / "nudged.exr");
    ASSERT_TRUE(failed.empty()) << failed;
    const GoldenMetrics m = measure(golden_channels(image::read_exr(dir / "nudged.exr"), furball),
                                    image::read_exr(golden_path(furball)), furball);
    std::cout << "camera moved by 20 ulps: " << describe(m) << "\n";
    EXPECT_GT(m.compare.max_error, 0.0) << "the nudge changed nothing: the test shows nothing";
    const std::vector<std::string> broken = broken_thresholds(m, furball.thresholds);
    EXPECT_TRUE(broken.empty()) << "a rounding-level change fails: " << (broken.empty() ? "" : broken[0]);
}

} // namespace
} // namespace fg::test
