// `furgather view` under a virtual X server (Debian's xvfb) on lavapipe, driven by a --script:
// the window opens, renders progressively, takes screenshots through its own P key, survives a
// resize and an iconify, and closes; with --validation any validation message would make the
// exit code 3. Each screenshot must equal `furgather render` of the scene JSON the viewer
// printed for it: the viewer renders with the batch renderer's own passes at the same settings
// and camera, and the renderer is deterministic, so the images must be identical (max error
// 0 over every colour channel); the view also takes --cull-rays, which changes no pixel, and the
// batch render without it still matches. Budget: about 25 s on 2 cores, most of it the
// validation layers.
#include "../cli_run.h"
#include "../scene/scene_test_util.h"
#include "image/compare.h"
#include "image/exr_reader.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace fg::test {
namespace {

namespace fs = std::filesystem;

// Spp 4 so the viewer goes through all three of its progressive levels; a specular density
// that printf's %g does not hold (1.33333337 as a float) for the keys' steps.
const char* kBallScene = R"({
  "furgather_scene": 1,
  "camera": {"eye": [0, 0.8, 3.2], "target": [0, 0, 0], "fov": 40, "resolution": [64, 48]},
  "skins": [{"name": "ball", "sphere": {"radius": 1, "subdivisions": 2}}],
  "grooms": [{"name": "fuzz", "procedural": {"count": 300, "length": 0.3, "points": 4}}],
  "render": {"spp": 4, "diffuse_rays": 8, "specular_rays": 8, "specular_density": 1.3333333}
})";

// Shot 1: the scene's own camera. Then an orbit and a pan (the mouse handlers), the lobe model
// and the occlusion mode switched and three settings stepped (the key handler), the depth
// channel shown, a resize (a new swapchain), iconify and restore, the cache heat map shown, and
// shot 2.
const char* kScript = R"(
refined
key P
drag 40 -15
drag 5 3 right
key L
key O
key ]
key shift+]
key shift+D
key 4
resize 80 60
refined
iconify
restore
key 7
frames 2
key P
close
)";

bool have_xvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

std::vector<nlohmann::json> json_lines(const std::string& output) {
    std::vector<nlohmann::json> out;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);)
        if (line.starts_with("{\"camera\"")) out.push_back(nlohmann::json::parse(line));
    return out;
}

TEST(ViewCli, WithoutADisplayPrintsOneLineAndExits2) {
    const ScratchDir dir;
    write_file(dir / "ball.json", kBallScene);
    const RunResult r =
        run_furgather("view " + (dir / "ball.json").string(), "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
}

// The flags view shares with render are read by the same code (session/command_flags.h): a
// switch (--cull-rays), a mode option and a setting get past the command line to the display.
TEST(ViewCli, TakesRendersSharedFlags) {
    const ScratchDir dir;
    write_file(dir / "ball.json", kBallScene);
    const std::string scene = (dir / "ball.json").string();
    const RunResult r = run_furgather("view " + scene + " --cull-rays --skin-rays 4 --spp 1",
                                      "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
    for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
             {"--cul-rays", "view: unknown option '--cul-rays'; did you mean '--cull-rays'?"},
             {"--sizes 64x48", "did you mean '--size'?"},
             {"--spp", "--spp needs a value"},
             {"--spp 3", "--spp: must be a square number"},
             {"--skin-rays -1", "--skin-rays: must be an integer in [0, 65536]"}}) {
        const RunResult bad = run_furgather("view " + scene + " " + args);
        EXPECT_EQ(bad.exit_code, 2) << args << "\n" << bad.output;
        EXPECT_NE(bad.output.find(message), std::string::npos) << args << "\n" << bad.output;
    }
}

TEST(ViewCli, HelpListsTheKeysAndOptions) {
    const RunResult r = run_furgather("view --help");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* want : {"usage: furgather view", "--script FILE", "--screenshot BASE",
                             "--validation", "--reference-rays,", "--cull-rays", "P  screenshot",
                             "cache on/off", "kajiya-kay"})
        EXPECT_NE(r.output.find(want), std::string::npos) << want << "\n" << r.output;
}

TEST(ViewCli, ScriptedSessionMatchesTheBatchRender) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is missing (tools/install-deps installs xvfb)";
    const ScratchDir dir;
    write_file(dir / "ball.json", kBallScene);
    write_file(dir / "script.txt", kScript);
    const RunResult r = run_furgather("view " + (dir / "ball.json").string() +
                                          " --validation --cull-rays --screenshot " + (dir / "shot").string() +
                                          " --script " + (dir / "script.txt").string(),
                                      "timeout 180 xvfb-run -a");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
    const std::vector<nlohmann::json> views = json_lines(r.output);
    ASSERT_EQ(views.size(), 2u) << r.output;

    // The first shot is the scene's camera; the second one moved and the window grew.
    EXPECT_EQ(views[0]["camera"]["resolution"], nlohmann::json::array({64, 48}));
    EXPECT_EQ(views[1]["camera"]["resolution"], nlohmann::json::array({80, 60}));
    EXPECT_NE(views[1]["camera"]["eye"], views[0]["camera"]["eye"]);
    EXPECT_EQ(views[1]["hair_material"]["model"], "kajiya-kay");
    EXPECT_EQ(views[1]["occlusion"]["mode"], "raytraced");
    // The keys step the fields themselves: x2 of the float, not of its printed "1.33333".
    EXPECT_EQ(views[1]["render"]["diffuse_density"].get<float>(), 4.0f);
    EXPECT_EQ(views[1]["render"]["specular_density"].get<float>(), 2.0f * 1.3333333f);
    EXPECT_EQ(views[1]["render"]["diffuse_rays"], 4);

    for (std::size_t i = 0; i < views.size(); ++i) {
        SCOPED_TRACE("screenshot " + std::to_string(i + 1));
        const std::string n = std::to_string(i + 1);
        ASSERT_TRUE(fs::exists(dir / ("shot-" + n + ".png")));
        // The paste the viewer promises: camera and render replace, the rest merges.
        nlohmann::json scene = nlohmann::json::parse(kBallScene);
        scene["camera"] = views[i]["camera"];
        scene["render"] = views[i]["render"];
        scene["occlusion"].merge_patch(views[i]["occlusion"]);
        scene["hair_material"].merge_patch(views[i]["hair_material"]);
        const fs::path pasted = dir / ("pasted-" + n + ".json");
        write_file(pasted, scene.dump());
        const fs::path ref = dir / ("ref-" + n + ".exr");
        const RunResult rr = run_furgather("render " + pasted.string() + " --quiet -o " + ref.string());
        ASSERT_EQ(rr.exit_code, 0) << rr.output;

        const image::Image shot = image::read_exr(dir / ("shot-" + n + ".exr"));
        const image::Image batch = image::read_exr(ref);
        image::CompareOptions opt;
        opt.channels = {"R", "G", "B", "A", "diffuse.R", "diffuse.G", "diffuse.B", "specular.R",
                        "specular.G", "specular.B", "hairCoverage"};
        const image::CompareResult c = image::compare_images(shot, batch, opt, "screenshot", "render");
        EXPECT_EQ(c.pixels, std::size_t(shot.width) * std::size_t(shot.height));
        EXPECT_GT(c.mean_b, 0.0); // not two black images
        EXPECT_EQ(c.max_error, 0.0) << "relative RMSE " << c.relative_rmse;
        const auto& shot_ids = shot.find("id")->ids;
        EXPECT_EQ(shot_ids, batch.find("id")->ids);
    }
}

} // namespace
} // namespace fg::test
