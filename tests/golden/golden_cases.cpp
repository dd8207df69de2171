#include "golden/golden_cases.h"

#include "../cli_run.h"
#include "image/diff_images.h"
#include "image/exr_writer.h"
#include "image/flip.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace fg::test {
namespace {

namespace fs = std::filesystem;

std::string g_common_args;

GoldenThresholds thresholds_of(const nlohmann::json& j) {
    GoldenThresholds t;
    t.relative_rmse = j.at("relative_rmse").get<double>();
    t.max_error = j.at("max_error").get<double>();
    t.over_error = j.at("over").at("error").get<double>();
    t.over_fraction = j.at("over").at("fraction").get<double>();
    t.flip_mean = j.at("flip_mean").get<double>();
    return t;
}

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.4g", v);
    return buf;
}

} // namespace

fs::path golden_dir() { return fs::path(FURGATHER_SOURCE_DIR) / "tests" / "golden"; }
fs::path golden_path(const GoldenCase& c) { return golden_dir() / (c.name + ".exr"); }
fs::path golden_failure_dir() { return fs::path(FURGATHER_GOLDEN_FAILURE_DIR); }

std::vector<GoldenCase> load_golden_cases() {
    const fs::path file = golden_dir() / "goldens.json";
    try {
        std::ifstream in(file);
        if (!in) throw std::runtime_error("cannot open");
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.at("format").get<int>() != 1) throw std::runtime_error("format must be 1");
        g_common_args = j.at("common_args").get<std::string>();
        std::vector<GoldenCase> cases;
        for (const auto& e : j.at("cases")) {
            GoldenCase c;
            c.name = e.at("name").get<std::string>();
            c.scene = e.at("scene").is_null() ? "" : e.at("scene").get<std::string>();
            c.args = e.at("args").get<std::string>();
            c.channels = e.at("channels").get<std::vector<std::string>>();
            c.thresholds = thresholds_of(e.at("thresholds"));
            cases.push_back(std::move(c));
        }
        if (cases.empty()) throw std::runtime_error("no cases");
        return cases;
    } catch (const std::exception& e) {
        GoldenCase bad;
        bad.name = "unreadable_data_file";
        bad.load_error = file.string() + ": " + e.what();
        return {bad};
    }
}

std::string render_args(const GoldenCase& c) {
    std::string a;
    if (!c.scene.empty()) a += "'" + (fs::path(FURGATHER_SOURCE_DIR) / c.scene).string() + "' ";
    return a + g_common_args + " " + c.args;
}

std::string render_case(const GoldenCase& c, const fs::path& out, const std::string& env_prefix) {
    const RunResult r = run_furgather("render " + render_args(c) + " -o '" + out.string() + "'", env_prefix);
    if (r.exit_code == 0) return "";
    return "furgather render " + render_args(c) + " exited " + std::to_string(r.exit_code) + ":\n" + r.output;
}

image::Image golden_channels(const image::Image& render, const GoldenCase& c) {
    image::Image g(render.width, render.height);
    for (const std::string& name : c.channels) {
        const image::Channel* src = render.find(name);
        if (!src) throw std::runtime_error("the render has no channel '" + name + "'");
        g.add(name, src->type) = *src;
    }
    return g;
}

GoldenMetrics measure(const image::Image& actual, const image::Image& golden, const GoldenCase& c) {
    GoldenMetrics m;
    image::CompareOptions o;
    o.channels = c.channels;
    o.threshold = c.thresholds.over_error;
    m.compare = image::compare_images(actual, golden, o, "render", golden_path(c).string());
    m.flip_map = image::flip_map(image::preview_srgb(actual), image::preview_srgb(golden),
                                 image::flip_default_ppd());
    m.flip_mean = image::flip_mean(m.flip_map);
    return m;
}

std::vector<std::string> broken_thresholds(const GoldenMetrics& m, const GoldenThresholds& t) {
    std::vector<std::string> broken;
    auto check = [&](const char* what, double v, double limit) {
        if (!(v <= limit)) broken.push_back(std::string(what) + " " + fmt(v) + " > " + fmt(limit));
    };
    check("relative RMSE", m.compare.relative_rmse, t.relative_rmse);
    check("max error", m.compare.max_error, t.max_error);
    check(("fraction of pixels over " + fmt(t.over_error)).c_str(), m.compare.fraction_over_threshold,
          t.over_fraction);
    check("FLIP mean", m.flip_mean, t.flip_mean);
    return broken;
}

std::string describe(const GoldenMetrics& m) {
    return "relative RMSE " + fmt(m.compare.relative_rmse) + ", max error " + fmt(m.compare.max_error) +
           ", over " + fmt(m.compare.fraction_over_threshold) + ", FLIP mean " + fmt(m.flip_mean) +
           ", mean " + fmt(m.compare.mean_a) + " (golden " + fmt(m.compare.mean_b) + ")";
}

std::string write_failure_images(const GoldenCase& c, const image::Image& actual_render,
                                 const image::Image& golden, const GoldenMetrics& m) {
    const fs::path dir = golden_failure_dir();
    fs::create_directories(dir);
    const fs::path exr = dir / (c.name + ".actual.exr"), heat = dir / (c.name + ".heatmap.png"),
                   side = dir / (c.name + ".side_by_side.png");
    image::write_exr(exr, actual_render);
    image::write_heat_map(heat, golden.width, golden.height, m.flip_map);
    image::write_side_by_side(side, image::preview_srgb(actual_render), image::preview_srgb(golden), m.flip_map);
    return exr.string() + "\n" + heat.string() + "\n" + side.string() + "\n";
}

} // namespace fg::test
