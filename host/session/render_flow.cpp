#include "session/render_flow.h"

#include "core/error.h"
#include "image/exr_writer.h"
#include "image/png_writer.h"
#include "bvh/bvh.h"
#include "prep/child_strands.h"
#include "prep/strand_prep.h"
#include "render/frame_image.h"
#include "scene/default_scene.h"
#include "scene/overrides.h"
#include "scene/scene_assets.h"
#include "scene/scene_json.h"
#include "scene/settings_schema.h"
#include "vk/context.h"

#include <cctype>

namespace fg::session {
namespace {

// "diffuse_rays" -> "diffuseRays", the header's spelling.
std::string camel_case(std::string_view name) {
    std::string out;
    for (std::size_t i = 0; i < name.size(); ++i)
        out += name[i] == '_' && i + 1 < name.size() ? static_cast<char>(std::toupper(name[++i])) : name[i];
    return out;
}

// The settings the table reports (as rendered: `sc` is rendered_settings'), under furgather/.
void add_settings(const scene::Scene& sc, image::ExrAttributes& a) {
    for (const scene::Setting& s : scene::settings()) {
        if (s.report.empty()) continue;
        const std::string name = "furgather/" + camel_case(s.report);
        const nlohmann::json v = scene::report_value(s, sc);
        // "auto" or a number: one attribute type whichever it is, a string ("auto", "1.5").
        if (s.type == scene::SettingType::AutoNumber) a.strings[name] = scene::value_text(s, sc);
        else if (v.is_boolean()) a.ints[name] = v.get<bool>() ? 1 : 0;
        else if (v.is_number_integer()) a.ints[name] = v.get<int>();
        else if (v.is_number()) a.floats[name] = v.get<float>();
        else if (v.is_string()) a.strings[name] = v.get<std::string>();
        // Arrays (the resolution): the header's data window says it already.
    }
}

image::ExrAttributes attributes_of(const scene::Scene& sc, const render::FrameStats& s,
                                   const vk::Context& ctx, int frame, bool reference) {
    image::ExrAttributes a;
    a.strings["furgather/scene"] = sc.source;
    a.strings["furgather/device"] = ctx.info().name;
    a.strings["furgather/mode"] = reference ? "reference" : "cache";
    a.ints["furgather/frame"] = frame;
    add_settings(sc, a);
    a.floats["furgather/wallMs"] = float(s.wall_ms);
    for (const auto& p : s.passes) a.floats["furgather/passMs/" + p.label] = float(p.milliseconds);
    a.strings["furgather/raysTraced"] = std::to_string(s.counters.gather_rays);
    return a;
}

} // namespace

scene::Scene scene_with_overrides(const std::optional<std::filesystem::path>& file,
                                  const Overrides& overrides) {
    scene::Scene sc;
    if (file) {
        // The description only: assets load once, in prepare_render, after the outputs are checked.
        sc = scene::load_scene_description(*file);
    } else {
        sc = scene::parse_scene_description(scene::default_scene_json(), std::filesystem::current_path(),
                                            "built-in furball");
    }
    for (const auto& [k, v] : overrides) scene::apply_override(sc, k, v);
    return sc;
}

scene::Scene rendered_settings(const scene::Scene& sc, const ModeOptions& mode) {
    // The settings only, not the assets.
    scene::Scene s{.source = sc.source, .camera = sc.camera, .hair = sc.hair,
                   .skin_material = sc.skin_material, .occlusion = sc.occlusion,
                   .environment = sc.environment, .render = sc.render};
    if (mode.reference) {
        s.render.cache = false;
        s.render.diffuse_rays = mode.reference_rays;
        s.render.specular_rays = s.render.specular_rays ? mode.reference_rays : 0;
    }
    return s;
}

void apply_settings(const scene::Scene& sc, const ModeOptions& mode, render::RenderSetup& setup) {
    render::set_render_settings(rendered_settings(sc, mode), setup);
    setup.quality.skin_rays = mode.skin_rays;
}

std::unique_ptr<render::RenderSetup> prepare_render(scene::Scene& sc, const ModeOptions& mode,
                                                    std::FILE* err) {
    scene::load_scene_assets(sc);
    // One BVH per skin for the children's roots and the strands' closest skin points.
    const std::vector<bvh::Bvh> skin_bvhs = scene::build_skin_bvhs(sc);
    scene::add_children(sc, &skin_bvhs);
    for (const std::string& w : sc.warnings) std::fprintf(err, "warning: %s\n", w.c_str());
    scene::check_cache_budget(sc, !mode.reference && sc.render.cache,
                              sc.render.specular_rays > 0 && glm::length(sc.hair.ks) > 0.0f);
    std::unique_ptr<render::RenderSetup> setup = render::make_render_setup(sc, &skin_bvhs);
    apply_settings(sc, mode, *setup);
    return setup;
}

void write_frame_files(const render::Frame& frame, const std::filesystem::path& exr,
                       const std::optional<std::filesystem::path>& png, const scene::Scene& sc,
                       const ModeOptions& mode,
                       const vk::Context& ctx, int frame_number, std::FILE* err) {
    image::Image img = render::frame_to_image(frame);
    const auto stats =
        image::write_exr(exr, img, attributes_of(rendered_settings(sc, mode), frame.stats, ctx,
                                                 frame_number, mode.reference));
    // Per channel, naming the file: clamped half samples, and NaNs written as 0 (a renderer bug).
    for (const std::string& w : image::exr_write_warnings(exr, stats))
        std::fprintf(err, "%s\n", w.c_str());
    if (png) image::write_png(*png, img);
}

} // namespace fg::session
