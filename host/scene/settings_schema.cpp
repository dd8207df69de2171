#include "scene/settings_schema.h"

#include "core/error.h"
#include "scene/child_params.h"
#include "scene/overrides.h"
#include "scene/render_limits.h"

#include <cctype>
#include <cstdio>

namespace fg::scene {
namespace {

// The enum names, spelled once.
constexpr ChoiceName kLobeModels[] = {{"cone-shell", int(LobeModel::ConeShell)},
                                      {"kajiya-kay", int(LobeModel::KajiyaKay)}};
constexpr ChoiceName kOcclusionModes[] = {{"volumetric", int(OcclusionMode::Volumetric)},
                                          {"raytraced", int(OcclusionMode::Raytraced)},
                                          {"none", int(OcclusionMode::None)}};
constexpr ChoiceName kLayerKinds[] = {{"grid", int(LayerKind::Grid)}, {"column", int(LayerKind::Column)}};
constexpr ChoiceName kEnvironmentKinds[] = {{"file", int(EnvironmentKind::File)},
                                            {"sky", int(EnvironmentKind::Sky)},
                                            {"constant", int(EnvironmentKind::Constant)}};

// ---- Cross-field rules (each names the other setting as the reader knows it) ----

const Setting& at(std::string_view section, std::string_view key) { return *find_setting(section, key); }

std::string integer_text(double v) { return std::to_string(static_cast<long long>(v)); }

SettingProblem spp_square(const Scene& s, Via) {
    if (is_valid_spp(s.render.spp)) return {};
    return {std::string(kSppRule) + ", got " + std::to_string(s.render.spp)};
}

// min_points <= max_points. The scene file reads both, then checks (blaming min_points); the
// command line checks the flag just given against the other's current value.
SettingProblem min_points_rule(const Scene& s, Via via) {
    if (via == Via::Json || s.render.min_points <= s.render.max_points) return {};
    return {"must not exceed " + setting_name(at("render", "max_points"), via) + " (" +
            std::to_string(s.render.max_points) + "), got '" + std::to_string(s.render.min_points) + "'"};
}
SettingProblem max_points_rule(const Scene& s, Via via) {
    if (s.render.min_points <= s.render.max_points) return {};
    const Setting& min = at("render", "min_points");
    if (via == Via::Json)
        return {"must not exceed " + setting_name(at("render", "max_points"), via) + " (" +
                    std::to_string(s.render.max_points) + ")",
                &min};
    return {"must not be below " + setting_name(min, via) + " (" + std::to_string(s.render.min_points) +
            "), got '" + std::to_string(s.render.max_points) + "'"};
}

// theta_min <= theta_max, checked once both are read (blaming theta_min).
SettingProblem theta_rule(const Scene& s, Via) {
    if (s.hair.diffuse_theta_min <= s.hair.diffuse_theta_max) return {};
    return {"must not exceed theta_max (" + integer_text(s.hair.diffuse_theta_max) + ")",
            &at("hair_material", "diffuse.theta_min")};
}

// density_scale scales the auto density only.
std::string scale_needs_auto(const Scene& s, Via via) {
    if (s.occlusion.density_auto) return {};
    return via == Via::Json ? "scales the auto density only; with a number density, set the number"
                            : "scales the auto density only (--density auto)";
}

std::string color_needs_constant(const Scene& s, Via) {
    return s.environment.kind == EnvironmentKind::Constant
               ? std::string()
               : "only an environment of type 'constant' has a color";
}

// ---- Custom fields ----

// N_O for every strand: a fixed direction or "from_root_tangent".
void read_normal_override(const JsonObject& o, std::string_view key, Scene& sc, const std::filesystem::path&) {
    auto n = o.find(key);
    if (!n) return;
    if (n->is_string()) {
        n->choice({"from_root_tangent"});
        sc.occlusion.normal = OcclusionNormal::RootTangent;
    } else {
        sc.occlusion.normal = OcclusionNormal::Fixed;
        sc.occlusion.fixed_normal = n->unit_vec3();
    }
}

// The environment image: required for type "file" (a lat-long .exr or .hdr), refused otherwise.
void read_environment_path(const JsonObject& o, std::string_view key, Scene& sc,
                           const std::filesystem::path& base) {
    Environment& env = sc.environment;
    if (env.kind != EnvironmentKind::File) {
        if (o.has(key)) o.fail(key, "only an environment of type 'file' has a path");
        return;
    }
    const JsonValue p = o.get(key);
    env.path = resolve_path(p, base);
    std::string ext = env.path.extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".exr" && ext != ".hdr")
        p.fail("must be a lat-long .exr or Radiance .hdr image, got '" + env.path.filename().string() + "'");
}

// --children N: children per guide of every groom with a children block.
void set_children(Scene& sc, std::string_view text) {
    const auto n = static_cast<uint32_t>(override_integer("children", text, 0, kMaxChildrenPerGuide));
    bool any = false;
    for (GroomSpec& g : sc.grooms)
        if (g.has_children_block) g.children.count = n, any = true;
    if (!any) override_error("children", "the scene has no groom with a children block", text);
}

#define FIELD(member) [](Scene& s) { return setting_ref(s.member); }
#define AUTO_FIELD(flag, number) [](Scene& s) { return setting_ref(s.flag, s.number); }

using T = SettingType;

// How to add a setting: give it a field (with its default) in scene.h's struct and one entry
// here, in its section, in the order the scene file reads it; add a row to its section's table
// in docs/scene-format.md, and with a flag `--flag` to its command-line paragraph (the
// SettingsDoc tests fail until the document and the table agree; tests/scene/overrides_test.cpp
// counts the flags that take a value, 15 today). The
// scene file, the command line (with `flag`), --help, the stats and the EXR header (with
// `report`), the viewer's title (`title`) and keys (`keys`) then follow. A rule between fields
// is a `check` (after the value is read) or a `refuse` (before); the renderer reads the field
// in render/scene_to_render.cpp. Hand-written elsewhere, because they are structural (arrays,
// objects of their own, references between them): camera, skins, grooms and their children
// blocks (scene_json.cpp, children_json.cpp); the mode options of `render` and `view`
// (--reference, --reference-rays, --skin-rays: session/command_flags.h) and render's
// --random-rays (cli/render_command.cpp).
const Setting kSettings[] = {
    // hair_material
    {.section = "hair_material", .key = "kd", .type = T::Colour, .range = kUnit,
     .doc = "diffuse colour", .ref = FIELD(hair.kd)},
    {.section = "hair_material", .key = "ks", .type = T::Colour, .range = kUnit,
     .doc = "specular colour", .ref = FIELD(hair.ks)},
    {.section = "hair_material", .key = "model", .flag = "lobes", .type = T::Choice,
     .choices = kLobeModels, .doc = "the hair lobes: the sketch's cone shells or Kajiya-Kay's reference",
     .ref = FIELD(hair.model), .report = "lobes", .title = true,
     .keys = {KeyStep::Cycle, {'L'}, {}}},
    {.section = "hair_material", .key = "diffuse.theta_min", .type = T::Number, .range = {0, 180},
     .doc = "diffuse cone-shell bound, degrees from the tangent", .ref = FIELD(hair.diffuse_theta_min)},
    {.section = "hair_material", .key = "diffuse.theta_max", .type = T::Number, .range = {0, 180},
     .doc = "the other bound, >= theta_min", .ref = FIELD(hair.diffuse_theta_max), .check = theta_rule},
    {.section = "hair_material", .key = "diffuse.importance", .type = T::Boolean,
     .doc = "importance sampling of the diffuse shell", .ref = FIELD(hair.diffuse_importance),
     .report = "diffuse_importance"},
    {.section = "hair_material", .key = "specular.half_width", .type = T::Number, .range = {0, 90},
     .doc = "half the specular shell's width about the mirror cone, degrees",
     .ref = FIELD(hair.specular_half_width)},
    {.section = "hair_material", .key = "specular.shift", .type = T::Number, .range = {-90, 90},
     .doc = "longitudinal shift of the mirror cone, degrees", .ref = FIELD(hair.specular_shift)},
    {.section = "hair_material", .key = "specular.importance", .type = T::Boolean,
     .doc = "importance sampling of the specular shell", .ref = FIELD(hair.specular_importance),
     .report = "specular_importance"},
    {.section = "hair_material", .key = "specular.exponent", .type = T::Number, .range = {0, 1e4},
     .doc = "n of kajiya-kay's cos^n specular", .ref = FIELD(hair.kajiya_kay_exponent)},
    // skin_material
    {.section = "skin_material", .key = "albedo", .type = T::Colour, .range = kUnit,
     .doc = "diffuse skin colour", .ref = FIELD(skin_material.albedo)},
    // occlusion
    {.section = "occlusion", .key = "mode", .flag = "occlusion", .type = T::Choice,
     .choices = kOcclusionModes, .doc = "hair occlusion of gather rays: the layer model, ray-traced, or none",
     .ref = FIELD(occlusion.mode), .report = "occlusion", .title = true,
     .keys = {KeyStep::Cycle, {'O'}, {}}},
    {.section = "occlusion", .key = "density", .flag = "density", .type = T::AutoNumber,
     .range = {0, 1e6}, .doc = "the layer's optical depth: from the groom (auto) or hand-set",
     .ref = AUTO_FIELD(occlusion.density_auto, occlusion.density), .report = "density", .title = true},
    {.section = "occlusion", .key = "density_scale", .flag = "density-scale", .type = T::Number,
     .range = {0, 1e6}, .doc = "multiplies the auto density", .ref = FIELD(occlusion.density_scale),
     .report = "density_scale", .refuse = scale_needs_auto},
    {.section = "occlusion", .key = "layer", .flag = "layer", .type = T::Choice, .choices = kLayerKinds,
     .doc = "the auto density's shape: a grid in space, or a column per strand", .ref = FIELD(occlusion.layer),
     .report = "layer"},
    {.section = "occlusion", .key = "thickness", .type = T::AutoNumber, .range = kPositive,
     .doc = "the fur layer's thickness, scene units (auto: derived from the strands)",
     .ref = FIELD(occlusion.thickness)},
    {.section = "occlusion", .key = "normal_override", .type = T::Custom,
     .doc = "N_O of every strand: a direction or each root tangent", .read_json = read_normal_override,
     .doc_type = "[x, y, z] or \"from_root_tangent\"", .doc_default = "none"},
    {.section = "occlusion", .key = "skin", .type = T::Boolean,
     .doc = "gather rays are tested against the skin", .ref = FIELD(occlusion.skin),
     .report = "skin_occlusion"},
    {.section = "occlusion", .key = "near_distance", .flag = "near-distance", .type = T::Number,
     .range = {0, 1e3}, .doc = "the hybrid: hair traced over this many layer thicknesses, the layer beyond (0: off)",
     .ref = FIELD(occlusion.near_distance), .report = "near_distance"},
    // environment
    {.section = "environment", .key = "type", .type = T::Choice, .choices = kEnvironmentKinds,
     .doc = "a lat-long image, the built-in sky, or a constant", .ref = FIELD(environment.kind)},
    {.section = "environment", .key = "path", .type = T::Custom, .doc = "the lat-long image (type file)",
     .read_json = read_environment_path, .doc_type = "path", .doc_default = "required for `file`"},
    {.section = "environment", .key = "color", .type = T::Colour, .range = {0, 1e6},
     .doc = "the constant's colour", .ref = FIELD(environment.color), .refuse = color_needs_constant},
    {.section = "environment", .key = "intensity", .type = T::Number, .range = {0, 1e6},
     .doc = "multiplier", .ref = FIELD(environment.intensity)},
    {.section = "environment", .key = "rotation", .type = T::Number, .range = {-3600, 3600},
     .doc = "degrees about +y", .ref = FIELD(environment.rotation_degrees)},
    // render
    {.section = "render", .key = "spp", .flag = "spp", .type = T::Integer, .range = {1, kMaxSpp},
     .doc = "camera samples per pixel, a square", .ref = FIELD(render.spp), .report = "spp",
     .title = true, .keys = {KeyStep::SquareSide, {'A'}, {'A', true}}, .check = spp_square},
    {.section = "render", .key = "diffuse_rays", .flag = "diffuse-rays", .type = T::Integer,
     .range = {0, kMaxGatherRays}, .doc = "diffuse gather rays per shading point",
     .ref = FIELD(render.diffuse_rays), .report = "diffuse_rays", .title = true,
     .keys = {KeyStep::Double, {'D'}, {'D', true}}},
    {.section = "render", .key = "specular_rays", .flag = "specular-rays", .type = T::Integer,
     .range = {0, kMaxGatherRays}, .doc = "specular gather rays per shading point",
     .ref = FIELD(render.specular_rays), .report = "specular_rays", .title = true,
     .keys = {KeyStep::Double, {'S'}, {'S', true}}},
    {.section = "render", .key = "diffuse_density", .flag = "diffuse-density", .type = T::Number,
     .range = kDensityRange, .doc = "pixels of strand screen length per diffuse cache point",
     .ref = FIELD(render.diffuse_density), .report = "diffuse_density", .title = true,
     .keys = {KeyStep::Double, {']'}, {'['}}},
    {.section = "render", .key = "specular_density", .flag = "specular-density", .type = T::Number,
     .range = kDensityRange, .doc = "the same per specular cache point",
     .ref = FIELD(render.specular_density), .report = "specular_density", .title = true,
     .keys = {KeyStep::Double, {']', true}, {'[', true}}},
    {.section = "render", .key = "min_points", .flag = "min-points", .type = T::Integer,
     .range = {1, kMaxCachePoints}, .doc = "cache points per strand, at least",
     .ref = FIELD(render.min_points), .report = "min_points", .check = min_points_rule},
    {.section = "render", .key = "max_points", .flag = "max-points", .type = T::Integer,
     .range = {1, kMaxCachePoints}, .doc = "cache points per strand, at most (>= min_points)",
     .ref = FIELD(render.max_points), .report = "max_points", .check = max_points_rule},
    {.section = "render", .key = "cache", .flag = "cache", .type = T::Boolean,
     .doc = "the shading cache (off: every hair sample gathers)", .ref = FIELD(render.cache),
     .report = "cache", .title = true, .keys = {KeyStep::Toggle, {'C'}, {}}},
    // The command line's only
    {.section = "render", .flag = "cull-rays", .type = T::Switch,
     .doc = "skip the skin traversal of gather rays proved to miss the skin (the same image)",
     .ref = FIELD(render.cull_rays), .report = "cull_rays"},
    {.section = "camera", .flag = "resolution", .type = T::Size, .range = {1, double(kMaxResolution)},
     .doc = "the camera's resolution (camera.resolution)", .ref = FIELD(camera.resolution),
     .report = "resolution"},
    {.section = "grooms", .flag = "children", .type = T::Custom,
     .doc = "children per guide of every groom with a children block (0: the guides only)",
     .read_text = set_children, .doc_type = "integer"},
};

#undef FIELD
#undef AUTO_FIELD

} // namespace

std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::span<const Setting> settings() { return kSettings; }

const Setting* find_setting(std::string_view section, std::string_view key) {
    for (const Setting& s : kSettings)
        if (s.section == section && s.key == key && !key.empty()) return &s;
    return nullptr;
}

const Setting* find_flag(std::string_view flag) {
    for (const Setting& s : kSettings)
        if (s.flag == flag && !flag.empty()) return &s;
    return nullptr;
}

std::string setting_name(const Setting& s, Via via) {
    if (via == Via::Cli && !s.flag.empty()) return std::string(s.flag);
    const std::size_t dot = s.key.rfind('.');
    return std::string(dot == std::string_view::npos ? s.key : s.key.substr(dot + 1));
}

std::string_view choice_name(const Setting& s, const Scene& sc) {
    const EnumRef e = std::get<EnumRef>(s.ref(const_cast<Scene&>(sc)));
    const int v = e.get(e.field);
    for (const ChoiceName& c : s.choices)
        if (c.value == v) return c.name;
    return "?";
}

std::string value_text(const Setting& s, const Scene& sc, Via via) {
    if (!s.ref) return std::string(s.doc_default);
    // Reading only: the accessors take a Scene& so that one accessor serves reads and writes.
    const SettingRef r = s.ref(const_cast<Scene&>(sc));
    auto vec = [](auto v, int n) {
        std::string t;
        for (int i = 0; i < n; ++i) t += (i ? ", " : "[") + number_text(v[i]);
        return t + "]";
    };
    if (auto p = std::get_if<uint32_t*>(&r)) return std::to_string(**p);
    if (auto p = std::get_if<float*>(&r)) return number_text(**p);
    if (auto p = std::get_if<bool*>(&r))
        return via == Via::Cli ? (**p ? "on" : "off") : (**p ? "true" : "false");
    if (auto p = std::get_if<glm::vec3*>(&r)) return vec(**p, 3);
    if (auto p = std::get_if<glm::uvec2*>(&r)) return std::to_string((*p)->x) + "x" + std::to_string((*p)->y);
    if (std::holds_alternative<EnumRef>(r)) return std::string(choice_name(s, sc));
    if (auto p = std::get_if<AutoFloatRef>(&r)) return *p->is_auto ? "auto" : number_text(*p->number);
    if (auto p = std::get_if<std::optional<float>*>(&r)) return **p ? number_text(***p) : "auto";
    return "?";
}

std::string default_text(const Setting& s, Via via) {
    static const Scene defaults;
    return value_text(s, defaults, via);
}

std::string range_text(const Setting& s) {
    switch (s.type) {
    case T::Integer:
    case T::Size: return "[" + integer_text(s.range.lo) + ", " + integer_text(s.range.hi) + "]";
    case T::Number:
    case T::Colour:
    case T::AutoNumber: return s.range.text();
    case T::Choice: {
        std::string t;
        for (const ChoiceName& c : s.choices) t += (t.empty() ? "" : "|") + std::string(c.name);
        return t;
    }
    case T::Boolean:
    case T::Switch:
    case T::Custom: break;
    }
    return "";
}

std::string doc_type(const Setting& s) {
    switch (s.type) {
    case T::Integer: return "integer";
    case T::Number: return "number";
    case T::Boolean:
    case T::Switch: return "boolean";
    case T::Choice: return "string";
    case T::Colour: return "[r, g, b]";
    case T::AutoNumber: return "\"auto\" or number";
    case T::Size: return "[w, h]";
    case T::Custom: break;
    }
    return std::string(s.doc_type);
}

nlohmann::json report_value(const Setting& s, const Scene& sc) {
    const SettingRef r = s.ref(const_cast<Scene&>(sc));
    if (auto p = std::get_if<uint32_t*>(&r)) return **p;
    if (auto p = std::get_if<float*>(&r)) return **p;
    if (auto p = std::get_if<bool*>(&r)) return **p;
    if (auto p = std::get_if<glm::uvec2*>(&r)) return {(*p)->x, (*p)->y};
    if (auto p = std::get_if<AutoFloatRef>(&r))
        return *p->is_auto ? nlohmann::json("auto") : nlohmann::json(*p->number);
    if (std::holds_alternative<EnumRef>(r)) return std::string(choice_name(s, sc));
    return value_text(s, sc, Via::Json);
}

} // namespace fg::scene
