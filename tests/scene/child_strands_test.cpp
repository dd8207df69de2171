// Child strands from guides (scene/child_strands.h): the same bits on every run and thread
// count, roots on the skin, interpolated children inside their guides' span, the scene fields'
// errors, the hair budget's refusal before anything is generated, and inspect's counts.
#include "../cli_run.h"
#include "bvh/closest_point.h"
#include "bvh/triangle_bvh.h"
#include "prep/child_strands.h"
#include "scene/overrides.h"
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"
#include "scene/scene_assets.h"
#include "scene/scene_json.h"
#include "prep/strand_prep.h"
#include "scene_test_util.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <cstring>

namespace fg::test {
namespace {

using namespace fg::scene;

struct Fixture {
    Mesh skin = make_sphere(glm::vec3(0.0f), 1.0f, 4);
    bvh::Bvh bvh = bvh::build_triangle_bvh(skin);
    Groom guides;
    Fixture() {
        GrowParams g;
        g.count = 400;
        g.length = 0.4f;
        g.length_variation = 0.3f;
        g.points = 4; // few points, like the bear's guides
        g.curl_radius = 0.03f;
        g.curl_turns = 1;
        g.gravity = 0.8f;
        guides = grow_groom(skin, g);
    }
};

ChildParams params(ChildMode mode) {
    ChildParams p;
    p.count = 5;
    p.mode = mode;
    p.radius = 0.08f;
    p.tip_spread = mode == ChildMode::Simple ? 0.5f : 0.0f;
    p.clump = 0.3f;
    p.clump_shape = 2;
    p.length_variation = 0.2f;
    p.thickness_variation = 0.3f;
    p.seed = 17;
    return p;
}

bool same_bits(const Groom& a, const Groom& b) {
    return a.points.size() == b.points.size() && a.strand_offsets == b.strand_offsets &&
           std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(glm::vec3)) == 0 &&
           std::memcmp(a.radii.data(), b.radii.data(), a.radii.size() * sizeof(float)) == 0;
}

TEST(ChildStrands, SameBitsOnEveryRunAndThreadCount) {
    const Fixture f;
    for (ChildMode mode : {ChildMode::Simple, ChildMode::Interpolated}) {
        const ChildParams p = params(mode);
        const Groom one = generate_children(f.guides, p, &f.skin, &f.bvh, 1);
        ASSERT_EQ(one.strand_count(), f.guides.strand_count() * p.count);
        EXPECT_TRUE(same_bits(one, generate_children(f.guides, p, &f.skin, &f.bvh, 1)));
        for (unsigned threads : {2u, 3u, 8u})
            EXPECT_TRUE(same_bits(one, generate_children(f.guides, p, &f.skin, &f.bvh, threads)))
                << "threads " << threads;
        ChildParams other = p;
        other.seed = 18;
        EXPECT_FALSE(same_bits(one, generate_children(f.guides, other, &f.skin, &f.bvh, 2)));
    }
}

TEST(ChildStrands, ChildDependsOnlyOnItsIndexAndGuides) {
    // More children per guide keep the first ones: child k of guide g is the same strand.
    const Fixture f;
    ChildParams p = params(ChildMode::Simple);
    const Groom five = generate_children(f.guides, p, &f.skin, &f.bvh, 2);
    p.count = 1;
    const Groom one = generate_children(f.guides, p, &f.skin, &f.bvh, 2);
    // Child 0 of guide 0 has index 0 in both.
    const std::size_t n = one.point_count(0);
    ASSERT_EQ(five.point_count(0), n);
    EXPECT_EQ(std::memcmp(five.points.data(), one.points.data(), n * sizeof(glm::vec3)), 0);
}

TEST(ChildStrands, RootsLieOnTheSkin) {
    const Fixture f;
    for (ChildMode mode : {ChildMode::Simple, ChildMode::Interpolated}) {
        const Groom c = generate_children(f.guides, params(mode), &f.skin, &f.bvh, 2);
        double worst = 0;
        for (std::size_t s = 0; s < c.strand_count(); ++s)
            worst = std::max(worst, double(bvh::closest_point(f.bvh, f.skin, c.points[c.strand_offsets[s]]).distance));
        // The closest point is computed in float on a unit sphere: a few ulps.
        EXPECT_LT(worst, 1e-5) << (mode == ChildMode::Simple ? "simple" : "interpolated");
    }
}

TEST(ChildStrands, ThinnerThanGuidesAndMorePointsThanFewPointGuides) {
    const Fixture f;
    ChildParams p = params(ChildMode::Simple);
    p.thickness = 0.4f;
    const Groom c = generate_children(f.guides, p, &f.skin, &f.bvh, 2);
    const float guide_root = f.guides.radii[0];
    for (std::size_t s = 0; s < c.strand_count(); ++s) {
        EXPECT_EQ(c.point_count(s), kDefaultChildPoints); // guides have 4
        EXPECT_LE(c.radii[c.strand_offsets[s]], 0.4f * guide_root * 1.0001f);
        EXPECT_GT(c.radii[c.strand_offsets[s]], 0.4f * 0.7f * guide_root * 0.9999f);
    }
}

TEST(ChildStrands, InterpolatedChildrenStayWithinTheirGuidesSpan) {
    // Straight two-point guides on a plane, leaning every way with different lengths: a guide's
    // shape at arc fraction s is s * (tip - root), so a child blended from guides with weights
    // summing to 1 has its point at s inside the box of its guides' s * (tip - root) offsets.
    Mesh plane = make_plane(glm::vec3(0.0f), glm::vec2(4.0f), 8);
    const bvh::Bvh bvh = bvh::build_triangle_bvh(plane);
    Groom g;
    g.strand_offsets = {0};
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j) {
            const glm::vec3 root(-1.65f + 0.3f * float(i), 0.0f, -1.65f + 0.3f * float(j));
            const glm::vec3 lean(std::sin(float(i * 7 + j * 3)), 1.0f + 0.5f * float((i + j) % 3),
                                 std::cos(float(i * 5 + j)));
            g.points.push_back(root);
            g.points.push_back(root + 0.5f * lean);
            g.radii.insert(g.radii.end(), {0.01f, 0.005f});
            g.strand_offsets.push_back(uint32_t(g.points.size()));
        }
    ChildParams p;
    p.count = 6;
    p.mode = ChildMode::Interpolated;
    p.radius = 0.25f;
    p.seed = 3;
    std::vector<uint32_t> used;
    const Groom c = generate_children(g, p, &plane, &bvh, 2, nullptr, &used);
    ASSERT_EQ(c.strand_count(), 144u * 6);
    ASSERT_EQ(used.size(), c.strand_count() * p.guides);
    std::size_t blended = 0;
    for (std::size_t s = 0; s < c.strand_count(); ++s) {
        const glm::vec3 root = c.points[c.strand_offsets[s]];
        const std::size_t own = s / p.count;
        EXPECT_LE(glm::length(root - g.points[2 * own]), p.radius * 1.0001f);
        std::size_t n_used = 0;
        for (std::size_t i = 0; i < c.point_count(s); ++i) {
            const float t = float(i) / float(c.point_count(s) - 1);
            glm::vec3 lo(1e30f), hi(-1e30f);
            n_used = 0;
            for (uint32_t k = 0; k < p.guides; ++k) {
                const uint32_t gi = used[s * p.guides + k];
                if (gi == kNoGuide) continue;
                ++n_used;
                const glm::vec3 d = t * (g.points[2 * gi + 1] - g.points[2 * gi]);
                lo = glm::min(lo, d), hi = glm::max(hi, d);
            }
            ASSERT_GT(n_used, 0u);
            const glm::vec3 q = c.points[c.strand_offsets[s] + i] - root;
            for (int a = 0; a < 3; ++a) {
                EXPECT_GE(q[a], lo[a] - 1e-5f) << "child " << s << " point " << i;
                EXPECT_LE(q[a], hi[a] + 1e-5f) << "child " << s << " point " << i;
            }
        }
        blended += n_used > 1;
    }
    // Most children really blend several guides (else the test above would be trivial).
    EXPECT_GT(blended, c.strand_count() * 9 / 10);
}

// --- the scene file ---

std::string scene_with_children(const std::string& children, const std::string& skin = "\"ball\"") {
    return R"({"furgather_scene": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "skins": [{"name": "ball", "sphere": {"radius": 1, "subdivisions": 2}}],
      "grooms": [{"name": "fuzz", "skin": )" + skin + R"(,
                  "procedural": {"count": 50, "length": 0.2, "points": 4},
                  "children": )" + children + "}]}";
}

::testing::AssertionResult bad(const std::string& children, std::initializer_list<std::string> parts) {
    return throws_input_error(
        [&] { parse_scene_description(scene_with_children(children), "/s", "s.json"); }, parts);
}

TEST(ChildrenJson, EveryFieldIsRead) {
    const Scene s = parse_scene_description(
        scene_with_children(R"({"count": 3, "mode": "interpolated", "radius": 0.05, "guides": 6,
            "clump": 0.4, "clump_shape": 2, "length_variation": 0.25, "thickness": 0.3,
            "thickness_variation": 0.2, "points": 12, "seed": 99, "keep_guides": false})"),
        "/s", "s.json");
    const ChildParams& c = s.grooms[0].children;
    EXPECT_EQ(c.count, 3u);
    EXPECT_EQ(c.mode, ChildMode::Interpolated);
    EXPECT_FLOAT_EQ(c.radius, 0.05f);
    EXPECT_EQ(c.guides, 6u);
    EXPECT_FLOAT_EQ(c.clump, 0.4f);
    EXPECT_FLOAT_EQ(c.clump_shape, 2.0f);
    EXPECT_FLOAT_EQ(c.length_variation, 0.25f);
    EXPECT_FLOAT_EQ(c.thickness, 0.3f);
    EXPECT_FLOAT_EQ(c.thickness_variation, 0.2f);
    EXPECT_EQ(c.points, 12u);
    EXPECT_EQ(c.seed, 99u);
    EXPECT_FALSE(c.keep_guides);
    const Scene d = parse_scene_description(scene_with_children(R"({"count": 2, "radius": 0.1, "tip_spread": 3})"),
                                            "/s", "s.json");
    EXPECT_EQ(d.grooms[0].children.mode, ChildMode::Simple);
    EXPECT_FLOAT_EQ(d.grooms[0].children.tip_spread, 3.0f);
    EXPECT_FLOAT_EQ(d.grooms[0].children.thickness, ChildParams{}.thickness);
    EXPECT_TRUE(d.grooms[0].children.keep_guides);
}

TEST(ChildrenJson, BadFieldsNameFileFieldAndProblem) {
    EXPECT_TRUE(bad(R"({"radius": 0.1})", {"s.json", "grooms[0].children", "count"}));
    EXPECT_TRUE(bad(R"({"count": 2})", {"s.json", "grooms[0].children", "radius"}));
    EXPECT_TRUE(bad(R"({"count": 1001, "radius": 0.1})", {"grooms[0].children.count", "[0, 1000]"}));
    EXPECT_TRUE(bad(R"({"count": 1.5, "radius": 0.1})", {"grooms[0].children.count"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": -1})", {"grooms[0].children.radius"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "mode": "simpel"})", {"grooms[0].children.mode", "simple"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "mode": "interpolated", "tip_spread": 1})",
                    {"grooms[0].children.tip_spread", "mode 'simple' only"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "guides": 3})",
                    {"grooms[0].children.guides", "mode 'interpolated' only"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "mode": "interpolated", "guides": 17})",
                    {"grooms[0].children.guides"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "thickness": 0})", {"grooms[0].children.thickness", "(0, 1]"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "length_variation": 1})",
                    {"grooms[0].children.length_variation", "[0, 1)"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "clump": 1.5})", {"grooms[0].children.clump"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "clump_shape": 0})", {"grooms[0].children.clump_shape"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "points": 1})", {"grooms[0].children.points"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "seed": -1})", {"grooms[0].children.seed"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "keep_guides": 1})", {"grooms[0].children.keep_guides"}));
    EXPECT_TRUE(bad(R"({"count": 2, "radius": 0.1, "tipspread": 1})", {"grooms[0].children", "tip_spread"}));
    EXPECT_TRUE(bad(R"(3)", {"grooms[0].children"}));
    EXPECT_TRUE(throws_input_error(
        [] {
            parse_scene_description(
                R"({"furgather_scene": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
                    "grooms": [{"hair": "x.hair", "children": {"count": 2, "radius": 1, "mode": "interpolated"}}]})",
                "/s", "s.json");
        },
        {"s.json", "grooms[0].children", "needs one"}));
}

TEST(ChildrenJson, LoadedScenesPrepareGuidesAndChildrenApart) {
    Scene s = parse_scene_description(scene_with_children(R"({"count": 3, "radius": 0.05})"), "/s", "s.json");
    load_scene_assets(s);
    add_children(s);
    ASSERT_EQ(s.child_data.size(), 1u);
    EXPECT_EQ(s.child_data[0].strand_count(), 150u);
    const PreparedHair h = prepare_hair(s);
    EXPECT_EQ(h.stats.guide_strands, 50u);
    EXPECT_EQ(h.stats.child_strands, 150u);
    EXPECT_EQ(h.stats.strands, 200u);
    // Every strand its own sample seed: the children's differ from the guides'.
    std::vector<uint32_t> seeds = h.seeds;
    std::sort(seeds.begin(), seeds.end());
    EXPECT_EQ(std::unique(seeds.begin(), seeds.end()), seeds.end());
    // --children overrides the count; keep_guides false renders the children only.
    apply_override(s, "children", "0");
    load_scene_assets(s);
    add_children(s);
    EXPECT_EQ(prepare_hair(s).stats.strands, 50u);
    s.grooms[0].children.keep_guides = false;
    apply_override(s, "children", "2");
    load_scene_assets(s);
    add_children(s);
    const PreparedHair c = prepare_hair(s);
    EXPECT_EQ(c.stats.guide_strands, 0u);
    EXPECT_EQ(c.stats.child_strands, 100u);
}

TEST(ChildrenJson, OverrideNeedsAChildrenBlock) {
    Scene s = parse_scene_description(
        R"({"furgather_scene": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})", "/s", "s.json");
    EXPECT_TRUE(throws_input_error([&] { apply_override(s, "children", "4"); },
                                   {"--children", "no groom with a children block"}));
    Scene t = parse_scene_description(scene_with_children(R"({"count": 3, "radius": 0.05})"), "/s", "s.json");
    EXPECT_TRUE(throws_input_error([&] { apply_override(t, "children", "1001"); }, {"--children", "[0, 1000]"}));
}

TEST(ChildrenBudget, TooManyChildrenRefusedBeforeGenerating) {
    // The bear: 48,113 guides of 4 points (10 after refinement), children of 8 points; 2^24
    // points hold the guides and 42 children per guide, not 43.
    Scene s = load_scene_description(source_dir() / "scenes/bear.json");
    apply_override(s, "children", "43");
    EXPECT_TRUE(throws_input_error([&] { load_scene_assets(s), add_children(s); },
                                   {"bear.json", "grooms[0].children.count", "43 children per guide",
                                    "16,777,216 points", "at most 42 children per guide fit"}));
    EXPECT_TRUE(s.child_data.empty() || s.child_data[0].strand_count() == 0);
}

TEST(ChildrenBudget, RenderRefusesWithExitTwo) {
    const ScratchDir dir;
    const RunResult q = run_furgather("render " + (source_dir() / "scenes/bear.json").string() +
                                      " --children 100 -o " + (dir / "x.exr").string());
    EXPECT_EQ(q.exit_code, 2) << q.output;
    EXPECT_NE(q.output.find("grooms[0].children.count: 100 children per guide"), std::string::npos) << q.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.exr"));
}

TEST(ChildrenBudget, CachePoolBoundRefusedBeforeTheRendererAllocates) {
    // The check counts strands only: 100,000 guides (no points needed) with 9 children each
    // are 10^6 strands; at min_points 2 each in the frame has at least 2 x 5 cache entries of
    // 16 bytes: 153 MiB, over 128 MiB; 8 children (900,000 strands, 137 MiB) neither, 7 fit.
    Scene s = parse_scene_description(scene_with_children(R"({"count": 9, "radius": 0.05})"), "/s", "s.json");
    s.groom_data.resize(1);
    s.groom_data[0].strand_offsets.assign(100001, 0);
    s.assets_loaded = true;
    s.render.min_points = 2;
    EXPECT_TRUE(throws_input_error([&] { check_cache_budget(s, true, true); },
                                   {"s.json", "grooms[0].children.count: 9 children per guide",
                                    "1,000,000 strands", "at most 7 children per guide fit"}));
    EXPECT_NO_THROW(check_cache_budget(s, false, true)); // reference mode: no cache
    EXPECT_NO_THROW(check_cache_budget(s, true, false)); // diffuse only: 76 MiB
    s.render.min_points = 1; // N = 2: 3 entries a lobe, 92 MiB
    EXPECT_NO_THROW(check_cache_budget(s, true, true));
    s.render.min_points = 2;
    s.grooms[0].children.count = 7;
    EXPECT_NO_THROW(check_cache_budget(s, true, true));
}

TEST(ChildrenInspect, ShowsGuidesAndChildrenApart) {
    const ScratchDir dir;
    write_file(dir / "c.json", scene_with_children(R"({"count": 4, "mode": "interpolated", "radius": 0.1})"));
    const RunResult r = run_furgather("inspect " + (dir / "c.json").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* want : {"groom 'fuzz' (procedural) on 'ball': 50 strands",
                             "children: 4 per guide (interpolated, radius 0.1), 200 strands, 1600 points",
                             "strand preprocessing: 250 strands (50 guides, 200 children)"})
        EXPECT_NE(r.output.find(want), std::string::npos) << want << "\n" << r.output;
}

} // namespace
} // namespace fg::test
