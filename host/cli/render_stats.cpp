#include "cli/render_stats.h"

#include "core/error.h"
#include "image/atomic_file.h"
#include "scene/settings_schema.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace fg::cli {
namespace {

nlohmann::json frame_json(const FrameRecord& f) {
    const render::FrameStats& s = f.stats;
    nlohmann::json passes = nlohmann::json::object();
    double gpu_total = 0.0;
    for (const auto& p : s.passes) {
        passes[p.label] = p.milliseconds;
        gpu_total += p.milliseconds;
    }
    const auto& c = s.counters;
    return {{"frame", f.frame},
            {"wall_ms", s.wall_ms},
            {"plan_ms", s.plan_ms},
            {"gpu_ms", gpu_total},
            {"pass_ms", passes},
            {"gather_rays", c.gather_rays},
            {"skin_shading_rays", c.skin_shading_rays},
            {"skipped_rays", c.skipped_rays},
            {"culled_rays", c.culled_rays},
            {"proved_rays", c.proved_rays},
            {"hair_samples", c.hair_samples},
            {"skin_samples", c.skin_samples},
            {"diffuse_gathered", c.diffuse_gathered},
            {"specular_gathered", c.specular_gathered},
            {"cache_points_allocated", uint64_t(s.diffuse_entries) + s.specular_entries},
            {"cache_points_requested", s.requested_entries},
            {"strands", s.strands},
            {"culled_strands", s.culled_strands},
            {"hair_segments_in_pieces", s.segments_in_pieces},
            {"visibility_pieces", s.visibility_pieces},
            {"submissions", s.submissions},
            {"peak_device_bytes", s.peak_device_bytes},
            {"skin_pass", s.skin_pass},
            {"specular_pass", s.specular},
            {"gather_pass", s.gather_pass}};
}

} // namespace

void write_render_stats(const std::filesystem::path& path, const scene::Scene& sc,
                        const StatsRun& run, const std::vector<FrameRecord>& frames) {
    // The scene's settings that the table reports, then the run's own.
    nlohmann::json settings = {{"scene", sc.source},
                               {"mode", run.reference ? "reference" : "cache"},
                               {"skin_rays", run.skin_rays},
                               {"random_rays", run.random_rays}};
    for (const scene::Setting& s : scene::settings())
        if (!s.report.empty()) settings[std::string(s.report)] = scene::report_value(s, sc);
    const nlohmann::json hair = {{"guide_strands", run.guide_strands},
                                 {"child_strands", run.child_strands},
                                 {"points", run.hair_points},
                                 {"load_seconds", run.load_seconds},
                                 {"children_seconds", run.children_seconds}};
    const render::SetupStats& r = run.setup.renderer;
    const nlohmann::json setup = {{"load_ms", run.load_ms()},
                                  {"device_ms", run.setup.device_ms},
                                  {"renderer_ms", r.total_ms},
                                  {"skin_ms", r.skin_ms},
                                  {"cull_masks_ms", r.cull_masks_ms},
                                  {"hair_bvh_ms", r.hair_bvh_ms},
                                  {"auto_layer_ms", r.auto_layer_ms},
                                  {"pipelines_ms", r.pipelines_ms}};
    nlohmann::json doc = {{"furgather_stats", 1}, {"device", run.device}, {"settings", settings},
                          {"hair", hair}, {"setup", setup},
                          {"frames", nlohmann::json::array()}};
    for (const FrameRecord& f : frames) doc["frames"].push_back(frame_json(f));

    image::AtomicFile file(path);
    {
        std::ofstream os(file.temp_path());
        os << doc.dump(2) << '\n';
        if (!os.flush()) throw InputError(path.string() + ": cannot write the statistics");
    }
    file.commit();
}

} // namespace fg::cli
