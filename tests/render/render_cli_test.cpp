// `furgather render` as a user meets it: bad input and impossible settings give exit 2 (a device
// limit 3) with a message naming the problem and leave no file behind; a frame
// range writes one complete OpenEXR per frame whose channels and header OpenEXR itself reads
// back; --preview, --quiet and the closing summary. Renders are tiny (32x24, 1 spp, 4 rays, a
// 300-strand ball) so each takes well under a second on lavapipe.
#include "../cli_run.h"
#include "../scene/scene_test_util.h"
#include "scratch_dir.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace fg::test {
namespace {

namespace fs = std::filesystem;

// A ball with short fur under the built-in sky; the camera orbits 20 degrees a frame about +y.
const char* kBallScene = R"({
  "furgather_scene": 1,
  "camera": {"eye": [0, 0.8, 3.2], "target": [0, 0, 0], "fov": 40, "resolution": [32, 24],
             "orbit": {"degrees_per_frame": 20}},
  "skins": [{"name": "ball", "sphere": {"radius": 1, "subdivisions": 2}}],
  "grooms": [{"name": "fuzz", "procedural": {"count": 300, "length": 0.3, "points": 4}}],
  "render": {"spp": 1, "diffuse_rays": 4, "specular_rays": 4}
})";

// Settings that keep every render tiny even where a case overrides one of them.
const std::string kTiny =
    " --resolution 32x24 --spp 1 --diffuse-rays 4 --specular-rays 4 --skin-rays 4";

// Every name in `dir`, hidden temporaries included, for "nothing was left behind".
std::set<std::string> names_in(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.insert(e.path().filename().string());
    return names;
}

std::string joined(const std::set<std::string>& names) {
    std::string s;
    for (const auto& n : names)
        s += " '" + n + "'";
    return s.empty() ? " (none)" : s;
}

class RenderCli : public ::testing::Test {
  protected:
    void SetUp() override {
        out_ = dir_ / "out";
        fs::create_directories(out_);
        write_file(scene(), kBallScene);
    }

    fs::path scene() const { return dir_ / "ball.json"; }
    RunResult render(const std::string& args) const {
        return run_furgather("render " + scene().string() + kTiny + " " + args);
    }

    ScratchDir dir_;
    fs::path out_;
};

TEST_F(RenderCli, HelpPrintsTheRenderUsage) {
    const RunResult r = run_furgather("render --help");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const char* want : {"usage: furgather render", "--frames A-B", "--preview PATH", "--quiet",
                             "--resolution WxH", "exit codes"})
        EXPECT_NE(r.output.find(want), std::string::npos) << "missing '" << want << "' in:\n"
                                                          << r.output;
}

struct BadCase {
    std::string args;    // after the scene and the tiny settings
    std::string message; // what the error must say
    bool outputs = true; // append -o and --preview into out/
};

// Each case exits 2 with its message and leaves out/ empty: the checks run before any file is
// opened, and a render that fails writes nothing.
TEST_F(RenderCli, BadInputExitsWithTwoTheMessageAndNoFile) {
    const std::vector<BadCase> cases = {
        {"--frobnicate", "unknown option '--frobnicate'"},
        {"--spx 4", "unknown option '--spx'; did you mean '--spp'?"},
        {"-x", "unknown option '-x'"},
        {"--spp", "--spp needs a value", false},
        {"--resolution 0x10",
         "--resolution: must be WIDTHxHEIGHT with each in [1, 16384], got '0x10'"},
        {"--resolution 100000x100000",
         "--resolution: must be WIDTHxHEIGHT with each in [1, 16384]"},
        {"--resolution 32", "--resolution: must be WIDTHxHEIGHT, e.g. 640x480"},
        {"--diffuse-rays -1", "--diffuse-rays: must be an integer in [0, 4096], got '-1'"},
        {"--specular-rays 5000", "--specular-rays: must be an integer in [0, 4096], got '5000'"},
        {"--skin-rays -3", "--skin-rays: must be an integer in [0, 65536], got '-3'"},
        {"--reference-rays 0", "--reference-rays: must be an integer in [1, 65536], got '0'"},
        {"--diffuse-density nan", "--diffuse-density: must be a number in"},
        {"--specular-density inf", "--specular-density: must be a number in"},
        {"--diffuse-density 0", "--diffuse-density: must be a number in"},
        {"--spp 0", "--spp: must be an integer in [1, 256], got '0'"},
        {"--spp 3", "--spp: must be a square number (1, 4, 9, 16, ..., 256), got 3"},
        {"--min-points 0", "--min-points: must be an integer in [1, 4096], got '0'"},
        {"--min-points 100", "--min-points: must not exceed max-points (64)"},
        {"--cache maybe", "--cache: must be on or off, got 'maybe'"},
        {"--occlusion fog", "--occlusion: must be volumetric, raytraced or none, got 'fog'"},
        {"--frames 3-1", "--frames: expected A-B with A <= B"},
        {"--frames 1-", "--frames: expected A-B"},
        {"--frames x", "--frames: expected A-B"},
        {"--frames 1-3x", "--frames: expected A-B"},
        {"--frames 1-99999999", "--frames: expected A-B"},
        {"other.json", "one scene file, got a second: 'other.json'"},
        {"-o " + (out_ / "x.png").string(),
         "-o: the output is OpenEXR and its name must end in .exr", false},
        {"-o " + (out_ / "x.exr").string() + " --preview " + (out_ / "x.jpg").string(),
         "--preview: the preview is a PNG and its name must end in .png", false},
        {"-o " + (out_ / "nowhere" / "x.exr").string(),
         "x.exr: cannot write: directory '" + (out_ / "nowhere").string() + "' does not exist",
         false},
        {"--stats " + (out_ / "x.txt").string(),
         "--stats: the statistics are JSON and their name must end in .json"},
        // The EXR and the preview could be written, the statistics not: none is.
        {"--stats " + (out_ / "nowhere" / "x.json").string(), "x.json: cannot write: directory"},
        // The EXR could be written, the preview not: neither is.
        {"-o " + (out_ / "x.exr").string() + " --preview " + (out_ / "nowhere" / "x.png").string(),
         "x.png: cannot write: directory", false},
    };
    for (const BadCase& c : cases) {
        const std::string outputs = c.outputs ? " -o " + (out_ / "x.exr").string() + " --preview " +
                                                    (out_ / "x.png").string()
                                              : "";
        const RunResult r = render(c.args + outputs);
        EXPECT_EQ(r.exit_code, 2) << c.args << ":\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos)
            << c.args << ": missing '" << c.message << "' in:\n"
            << r.output;
        EXPECT_TRUE(names_in(out_).empty()) << c.args << " left" << joined(names_in(out_));
        fs::remove_all(out_); // so one case's leftovers do not fail the next
        fs::create_directories(out_);
    }
}

TEST_F(RenderCli, BadSceneFileExitsWithTwoAndNoFile) {
    std::string text = kBallScene;
    text.insert(text.rfind('}'),
                R"(, "hair_material": {"diffuse": {"theta_min": 120, "theta_max": 60}})");
    write_file(dir_ / "bad.json", text);
    const RunResult r = run_furgather("render " + (dir_ / "bad.json").string() + " -o " +
                                      (out_ / "x.exr").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("bad.json: hair_material.diffuse.theta_min: must not exceed theta_max"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(names_in(out_).empty()) << joined(names_in(out_));
}

TEST_F(RenderCli, OutputThatIsADirectoryExitsWithTwoAndWritesNothing) {
    // The single output, and the second frame of a sequence: the first frame is not written
    // either, because every name is checked before the render starts.
    fs::create_directories(out_ / "x.exr");
    RunResult r = render("-o " + (out_ / "x.exr").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("x.exr: cannot write: it is a directory"), std::string::npos)
        << r.output;
    fs::create_directories(out_ / "seq.0002.exr");
    r = render("--frames 1-3 -o " + (out_ / "seq.exr").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("seq.0002.exr: cannot write: it is a directory"), std::string::npos)
        << r.output;
    EXPECT_EQ(names_in(out_), (std::set<std::string>{"x.exr", "seq.0002.exr"}))
        << joined(names_in(out_));
}

// Renders the device cannot hold. lavapipe's maxStorageBufferRange is 128 MiB: 16384 x 16384
// at 4 spp needs 8 GiB of visibility records (8 bytes a sample); 2048 x 2048 at 1 spp fits its
// 32 MiB of samples but not its 224 MiB of output pixels (56 bytes each); 16384 x 16384 at
// 256 spp is more than 2^32 samples. Each must be refused before anything is written, with a
// message that names the limit and says what to lower. Exceeding a device limit is a device
// failure: exit 3 (core/error.h).
TEST_F(RenderCli, RenderBeyondADeviceLimitFailsClearlyWithNoFile) {
    struct Case {
        const char* args;
        std::vector<std::string> any_of; // the message names the limit in one of these words
    };
    const std::vector<Case> cases = {
        {"--resolution 16384x16384 --spp 4", {"limit", "maxStorageBufferRange"}},
        {"--resolution 2048x2048 --spp 1", {"limit", "maxStorageBufferRange"}},
        {"--resolution 16384x16384 --spp 256", {"limit", "maxStorageBufferRange", "2^32"}},
    };
    for (const Case& c : cases) {
        const RunResult r = render(std::string(c.args) + " -o " + (out_ / "x.exr").string() +
                                   " --preview " + (out_ / "x.png").string());
        EXPECT_EQ(r.exit_code, 3) << c.args << "\n" << r.output;
        EXPECT_NE(r.output.find("lower the resolution or the samples per pixel"), std::string::npos)
            << c.args << ": no hint\n" << r.output;
        EXPECT_TRUE(std::any_of(
            c.any_of.begin(), c.any_of.end(),
            [&](const std::string& w) { return r.output.find(w) != std::string::npos; }))
            << c.args << ": the message does not name the limit:\n"
            << r.output;
        EXPECT_TRUE(names_in(out_).empty()) << c.args << " left" << joined(names_in(out_));
    }
}

bool is_png(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::array<unsigned char, 8> sig{};
    in.read(reinterpret_cast<char*>(sig.data()), sig.size());
    return in && sig == std::array<unsigned char, 8>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
}

std::vector<float> read_channel(const fs::path& p, const char* name) {
    Imf::InputFile file(p.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    std::vector<float> v(std::size_t(w) * std::size_t(h));
    Imf::FrameBuffer fb;
    fb.insert(name, Imf::Slice(Imf::FLOAT,
                               reinterpret_cast<char*>(v.data()) -
                                   (std::ptrdiff_t(dw.min.x) + std::ptrdiff_t(dw.min.y) * w) *
                                       std::ptrdiff_t(sizeof(float)),
                               sizeof(float), sizeof(float) * std::size_t(w)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return v;
}

TEST_F(RenderCli, SequenceWritesOneCompleteExrPerFrameWithChannelsAndHeader) {
    const fs::path exr = out_ / "seq.exr", png = out_ / "seq.png";
    RunResult r = render("--frames 1-3 --quiet -o " + exr.string() + " --preview " + png.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "") << "--quiet printed something";
    EXPECT_EQ(names_in(out_),
              (std::set<std::string>{"seq.0001.exr", "seq.0002.exr", "seq.0003.exr", "seq.0001.png",
                                     "seq.0002.png", "seq.0003.png"}))
        << joined(names_in(out_));

    const std::vector<std::pair<const char*, Imf::PixelType>> channels = {
        {"R", Imf::HALF},
        {"G", Imf::HALF},
        {"B", Imf::HALF},
        {"A", Imf::HALF},
        {"diffuse.R", Imf::HALF},
        {"diffuse.G", Imf::HALF},
        {"diffuse.B", Imf::HALF},
        {"specular.R", Imf::HALF},
        {"specular.G", Imf::HALF},
        {"specular.B", Imf::HALF},
        {"hairCoverage", Imf::HALF},
        {"Z", Imf::FLOAT},
        {"id", Imf::UINT}};
    std::vector<std::vector<float>> beauty;
    for (int f = 1; f <= 3; ++f) {
        const fs::path p = out_ / ("seq.000" + std::to_string(f) + ".exr");
        SCOPED_TRACE(p.string());
        EXPECT_TRUE(is_png(out_ / ("seq.000" + std::to_string(f) + ".png")));
        Imf::InputFile file(p.c_str());
        EXPECT_TRUE(file.isComplete());
        const Imf::Header& h = file.header();
        const Imath::Box2i dw = h.dataWindow();
        EXPECT_EQ(dw.max.x - dw.min.x + 1, 32);
        EXPECT_EQ(dw.max.y - dw.min.y + 1, 24);
        std::size_t count = 0;
        for (auto it = h.channels().begin(); it != h.channels().end(); ++it)
            ++count;
        EXPECT_EQ(count, channels.size()) << "unexpected channels";
        for (const auto& [name, type] : channels) {
            const Imf::Channel* c = h.channels().findChannel(name);
            ASSERT_NE(c, nullptr) << "no channel " << name;
            EXPECT_EQ(c->type, type) << name;
        }
        const auto* frame = h.findTypedAttribute<Imf::IntAttribute>("furgather/frame");
        ASSERT_NE(frame, nullptr);
        EXPECT_EQ(frame->value(), f);
        const auto* spp = h.findTypedAttribute<Imf::IntAttribute>("furgather/spp");
        ASSERT_NE(spp, nullptr);
        EXPECT_EQ(spp->value(), 1);
        const auto* rays = h.findTypedAttribute<Imf::IntAttribute>("furgather/diffuseRays");
        ASSERT_NE(rays, nullptr);
        EXPECT_EQ(rays->value(), 4);
        const auto* version = h.findTypedAttribute<Imf::StringAttribute>("furgather/version");
        ASSERT_NE(version, nullptr);
        EXPECT_EQ(version->value(), FURGATHER_VERSION);
        int passes = 0;
        for (auto it = h.begin(); it != h.end(); ++it) {
            if (!std::string(it.name()).starts_with("furgather/passMs/"))
                continue;
            ++passes;
            const auto* ms = dynamic_cast<const Imf::FloatAttribute*>(&it.attribute());
            ASSERT_NE(ms, nullptr) << it.name();
            EXPECT_GE(ms->value(), 0.0f) << it.name();
        }
        EXPECT_GE(passes, 3) << "pass timings in the header";
        EXPECT_NE(h.findTypedAttribute<Imf::FloatAttribute>("furgather/passMs/resolve"), nullptr);
        beauty.push_back(read_channel(p, "R"));
    }

    // Frame 1 alone is the same image bit for bit (the canonical per-strand samples make the
    // render deterministic), so the differences below come from the camera, not from noise.
    r = render("--frames 1 --quiet -o " + (out_ / "one.exr").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(read_channel(out_ / "one.exr", "R"), beauty[0]);
    // 20 degrees of orbit around a ball of randomly placed strands moves most of its silhouette
    // and fur: require at least a tenth of the pixels to change (about half do).
    for (int f = 1; f < 3; ++f) {
        std::size_t changed = 0;
        for (std::size_t i = 0; i < beauty[0].size(); ++i)
            changed += beauty[f][i] != beauty[0][i];
        EXPECT_GT(changed, beauty[0].size() / 10) << "frame " << f + 1 << " vs frame 1";
    }
}

TEST_F(RenderCli, SummaryNamesEveryPassRaysCachePointsAndMemory) {
    const fs::path exr = out_ / "one.exr";
    const RunResult r = render("-o " + exr.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::vector<std::string> want = {
        "rays traced",        "cache points",         "allocated", "requested", "gathered",
        "peak device memory", "wrote " + exr.string()};
    // Every pass the header times is in the summary too.
    Imf::InputFile file(exr.c_str());
    for (auto it = file.header().begin(); it != file.header().end(); ++it) {
        const std::string name = it.name();
        if (name.starts_with("furgather/passMs/"))
            want.push_back(name.substr(17));
    }
    EXPECT_GE(want.size(), 10u) << "no pass timings in the header";
    for (const std::string& w : want)
        EXPECT_NE(r.output.find(w), std::string::npos) << "missing '" << w << "' in:\n" << r.output;
    EXPECT_EQ(names_in(out_), std::set<std::string>{"one.exr"});
}

// --stats writes what the EXR header and the summary say, in JSON: the same settings, the
// same per-pass times (the header stores them as float), the same ray count.
TEST_F(RenderCli, StatsFileHoldsTheSettingsTimesAndCountersOfTheHeader) {
    const fs::path exr = out_ / "one.exr", json = out_ / "one.json";
    const RunResult r = render("--quiet -o " + exr.string() + " --stats " + json.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(names_in(out_), (std::set<std::string>{"one.exr", "one.json"}));
    std::ifstream is(json);
    const nlohmann::json doc = nlohmann::json::parse(is);
    const auto& s = doc.at("settings");
    EXPECT_EQ(s.at("spp"), 1);
    EXPECT_EQ(s.at("diffuse_rays"), 4);
    EXPECT_EQ(s.at("skin_rays"), 4);
    EXPECT_EQ(s.at("resolution"), nlohmann::json::array({32, 24}));
    EXPECT_EQ(s.at("mode"), "cache");
    EXPECT_EQ(s.at("random_rays"), false);
    ASSERT_EQ(doc.at("frames").size(), 1u);
    const auto& f = doc.at("frames")[0];

    Imf::InputFile file(exr.c_str());
    const Imf::Header& h = file.header();
    std::size_t passes = 0;
    for (auto it = h.begin(); it != h.end(); ++it) {
        const std::string name = it.name();
        if (!name.starts_with("furgather/passMs/")) continue;
        ++passes;
        const auto* ms = dynamic_cast<const Imf::FloatAttribute*>(&it.attribute());
        ASSERT_NE(ms, nullptr) << name;
        ASSERT_TRUE(f.at("pass_ms").contains(name.substr(17))) << name;
        EXPECT_FLOAT_EQ(float(f.at("pass_ms").at(name.substr(17)).get<double>()), ms->value()) << name;
    }
    EXPECT_EQ(f.at("pass_ms").size(), passes);
    EXPECT_GE(passes, 3u);
    const auto* wall = h.findTypedAttribute<Imf::FloatAttribute>("furgather/wallMs");
    ASSERT_NE(wall, nullptr);
    EXPECT_FLOAT_EQ(float(f.at("wall_ms").get<double>()), wall->value());
    const auto* rays = h.findTypedAttribute<Imf::StringAttribute>("furgather/raysTraced");
    ASSERT_NE(rays, nullptr);
    EXPECT_EQ(std::to_string(f.at("gather_rays").get<uint64_t>()), rays->value());
    EXPECT_GT(f.at("gather_rays").get<uint64_t>(), 0u);
    EXPECT_LE(f.at("hair_samples").get<uint64_t>() + f.at("skin_samples").get<uint64_t>(),
              32u * 24u);
    EXPECT_GT(f.at("cache_points_requested").get<uint64_t>(), 0u);
}

// --random-rays draws other rays: the same reference render with and without it differs on
// the hair (two independent estimates; tools/bench measures a reference's noise this way) and
// nowhere else (the skin's own gathers and the sky are unchanged).
TEST_F(RenderCli, RandomRaysChangeTheReferenceEstimate) {
    std::vector<std::vector<float>> beauty, coverage;
    for (const char* extra : {"", " --random-rays"}) {
        const fs::path exr = out_ / (std::string(extra).empty() ? "a.exr" : "b.exr");
        const fs::path json = out_ / "s.json";
        const RunResult r =
            render("--quiet --reference --reference-rays 4 -o " + exr.string() + " --stats " +
                   json.string() + extra);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        std::ifstream is(json);
        EXPECT_EQ(nlohmann::json::parse(is).at("settings").at("random_rays"), *extra != 0);
        Imf::InputFile file(exr.c_str());
        const Imath::Box2i dw = file.header().dataWindow();
        const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
        std::vector<float> g(std::size_t(w) * std::size_t(h)), c(g.size());
        Imf::FrameBuffer fb;
        fb.insert("G", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(g.data()), sizeof(float),
                                  sizeof(float) * std::size_t(w)));
        fb.insert("hairCoverage", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(c.data()),
                                             sizeof(float), sizeof(float) * std::size_t(w)));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        beauty.push_back(std::move(g));
        coverage.push_back(std::move(c));
    }
    std::size_t hair = 0, changed = 0, changed_without_hair = 0;
    for (std::size_t i = 0; i < beauty[0].size(); ++i) {
        EXPECT_EQ(coverage[0][i], coverage[1][i]) << "pixel " << i << ": the geometry moved";
        const bool differs = beauty[0][i] != beauty[1][i];
        if (coverage[0][i] > 0.0f) {
            ++hair;
            changed += differs;
        } else {
            changed_without_hair += differs;
        }
    }
    // 4 rays per lobe under a varying sky: a hair pixel keeps its value only if every one of
    // its samples' new rays lands on the same half-float, which a handful of pixels might.
    ASSERT_GT(hair, 20u) << "too little hair in the frame for the test";
    EXPECT_GE(changed, hair * 9 / 10) << changed << " of " << hair << " hair pixels changed";
    EXPECT_EQ(changed_without_hair, 0u);
}

} // namespace
} // namespace fg::test
