// `furgather inspect` as a user meets it: what it prints for a small scene, warnings on stderr
// for dropped strands, and exit code 2 with the message on bad input.
#include "../cli_run.h"
#include "scene/hair_writer.h"
#include "scene_test_util.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

namespace fg::test {
namespace {

const char* kSmallScene = R"({
  "furgather_scene": 1,
  "camera": {"eye": [0, 1, 4], "target": [0, 0, 0]},
  "skins": [{"name": "ball", "sphere": {"radius": 1, "subdivisions": 2}}],
  "grooms": [{"name": "fuzz", "procedural": {"count": 300, "length": 0.2, "points": 4}},
             {"name": "file", "hair": "g.hair", "skin": null}]
})";

void write_small_scene(const std::filesystem::path& dir) {
    scene::Groom g;
    g.strand_offsets = {0, 3, 4, 6};
    g.points = {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {1, 1, 1}, {2, 2, 2}, {2, 2, 2}};
    g.radii.assign(6, 0.01f);
    g.source = "test";
    // A .hair writer cannot write a single-point strand with the others unless segments vary:
    // strands of 3, 1 and 2 points (the last two are dropped: single point, zero length).
    scene::write_hair(dir / "g.hair", g);
    write_file(dir / "small.json", kSmallScene);
}

TEST(InspectCli, PrintsCountsBoundsPrepBvhAndMemory) {
    const ScratchDir dir;
    write_small_scene(dir);
    const RunResult r = run_furgather("inspect " + (dir / "small.json").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* want :
         {"counts: 1 meshes, 162 vertices, 320 triangles, 2 grooms, 301 strands, 1203 points",
          "skin 'ball' (sphere): 162 vertices, 320 triangles", "groom 'fuzz' (procedural) on 'ball': 300 strands",
          "groom 'file' (hair ", "on no skin: 1 strands", "bounds [", "strand preprocessing: 301 strands",
          "closed: inner ball of radius", "layer thickness", "skin BVH 'ball':", "hair BVH", "GPU memory",
          "hair points", "total",
          "warning: g.hair: dropped 1 strand (single point), 1 strand (zero length)"})
        EXPECT_NE(r.output.find(want), std::string::npos) << "missing '" << want << "' in:\n" << r.output;
}

TEST(InspectCli, BadInputExitsWithTwoAndTheMessage) {
    const ScratchDir dir;
    write_file(dir / "typo.json", R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0], "fvo": 3}})");
    RunResult r = run_furgather("inspect " + (dir / "typo.json").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("typo.json: camera.fvo: unknown field; did you mean 'fov'?"), std::string::npos) << r.output;

    r = run_furgather("inspect " + (dir / "missing.json").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("missing.json: cannot read"), std::string::npos) << r.output;

    // A truncated groom file named by the scene.
    write_file(dir / "cut.hair", std::string("HAIR\x01\x00\x00", 7));
    write_file(dir / "cut.json", R"({"furgather_scene": 1, "camera": {"eye": [0,0,5], "target": [0,0,0]},
        "grooms": [{"hair": "cut.hair"}]})");
    r = run_furgather("inspect " + (dir / "cut.json").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("cut.hair: byte 0: the 128-byte header needs 128 bytes"), std::string::npos) << r.output;

    EXPECT_EQ(run_furgather("inspect a.json b.json").exit_code, 2);
}

} // namespace
} // namespace fg::test
