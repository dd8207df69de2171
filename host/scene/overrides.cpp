#include "scene/overrides.h"

#include "core/error.h"
#include "scene/closest_name.h"
#include "scene/render_limits.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

namespace fg::scene {
namespace {

constexpr std::array<std::string_view, 15> kKeys = {
    "spp",        "diffuse-rays", "specular-rays", "diffuse-density", "specular-density",
    "min-points", "max-points",   "cache",         "occlusion",       "lobes",
    "resolution", "children",     "density",       "density-scale", "near-distance"};

[[noreturn]] void bad(std::string_view key, const std::string& problem, std::string_view value) {
    throw InputError("--" + std::string(key) + ": " + problem + ", got '" + std::string(value) + "'");
}

int64_t parse_integer(std::string_view key, std::string_view text, int64_t lo, int64_t hi) {
    int64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
        bad(key, "must be an integer in " + range, text);
    return v;
}

double parse_number(std::string_view key, std::string_view text, Range r) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || !r.contains(v))
        bad(key, "must be a number in " + r.text(), text);
    return v;
}

bool parse_switch(std::string_view key, std::string_view text) {
    if (text == "on" || text == "true" || text == "1") return true;
    if (text == "off" || text == "false" || text == "0") return false;
    bad(key, "must be on or off", text);
}

} // namespace

std::span<const std::string_view> override_keys() { return kKeys; }

void apply_override(Scene& scene, std::string_view key, std::string_view value) {
    RenderSettings& r = scene.render;
    if (key == "spp") {
        const int64_t spp = parse_integer(key, value, 1, kMaxSpp);
        if (!is_valid_spp(spp))
            throw InputError("--spp: " + std::string(kSppRule) + ", got " + std::string(value));
        r.spp = static_cast<uint32_t>(spp);
    } else if (key == "diffuse-rays") {
        r.diffuse_rays = static_cast<uint32_t>(parse_integer(key, value, 0, kMaxGatherRays));
    } else if (key == "specular-rays") {
        r.specular_rays = static_cast<uint32_t>(parse_integer(key, value, 0, kMaxGatherRays));
    } else if (key == "diffuse-density") {
        r.diffuse_density = static_cast<float>(parse_number(key, value, kDensityRange));
    } else if (key == "specular-density") {
        r.specular_density = static_cast<float>(parse_number(key, value, kDensityRange));
    } else if (key == "min-points" || key == "max-points") {
        const uint32_t n = static_cast<uint32_t>(parse_integer(key, value, 1, kMaxCachePoints));
        const bool min = key == "min-points";
        if (min ? n > r.max_points : n < r.min_points)
            bad(key, min ? "must not exceed max-points (" + std::to_string(r.max_points) + ")"
                         : "must not be below min-points (" + std::to_string(r.min_points) + ")",
                value);
        (min ? r.min_points : r.max_points) = n;
    } else if (key == "cache") {
        r.cache = parse_switch(key, value);
    } else if (key == "occlusion") {
        if (value == "volumetric") scene.occlusion.mode = OcclusionMode::Volumetric;
        else if (value == "raytraced") scene.occlusion.mode = OcclusionMode::Raytraced;
        else if (value == "none") scene.occlusion.mode = OcclusionMode::None;
        else bad(key, "must be volumetric, raytraced or none", value);
    } else if (key == "density") { // the occlusion layer's: auto or a hand-set optical depth
        if (value == "auto") {
            scene.occlusion.density_auto = true;
        } else {
            scene.occlusion.density = static_cast<float>(parse_number(key, value, {0, 1e6}));
            scene.occlusion.density_auto = false;
        }
    } else if (key == "density-scale") {
        if (!scene.occlusion.density_auto) bad(key, "scales the auto density only (--density auto)", value);
        scene.occlusion.density_scale = static_cast<float>(parse_number(key, value, {0, 1e6}));
    } else if (key == "near-distance") { // the hybrid's traced range, in layer thicknesses
        scene.occlusion.near_distance = static_cast<float>(parse_number(key, value, {0, 1e3}));
    } else if (key == "lobes") {
        if (value == "cone-shell") scene.hair.model = LobeModel::ConeShell;
        else if (value == "kajiya-kay") scene.hair.model = LobeModel::KajiyaKay;
        else bad(key, "must be cone-shell or kajiya-kay", value);
    } else if (key == "resolution") {
        const std::size_t x = value.find('x');
        if (x == std::string_view::npos) bad(key, "must be WIDTHxHEIGHT, e.g. 640x480", value);
        const std::string range = "must be WIDTHxHEIGHT with each in [1, " + std::to_string(kMaxResolution) + "]";
        int64_t w = 0, h = 0;
        const std::string_view ws = value.substr(0, x), hs = value.substr(x + 1);
        const auto a = std::from_chars(ws.data(), ws.data() + ws.size(), w);
        const auto b = std::from_chars(hs.data(), hs.data() + hs.size(), h);
        if (a.ec != std::errc() || a.ptr != ws.data() + ws.size() || b.ec != std::errc() ||
            b.ptr != hs.data() + hs.size() || w < 1 || h < 1 || w > kMaxResolution ||
            h > kMaxResolution)
            bad(key, range, value);
        scene.camera.resolution = {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
    } else if (key == "children") {
        // Children per guide of every groom with a children block (0: the guides only).
        const auto n = static_cast<uint32_t>(parse_integer(key, value, 0, kMaxChildrenPerGuide));
        bool any = false;
        for (GroomSpec& g : scene.grooms)
            if (g.has_children_block) g.children.count = n, any = true;
        if (!any) bad(key, "the scene has no groom with a children block", value);
    } else {
        throw InputError("--" + std::string(key) + ": " +
                         unknown_name_message("render setting", key, kKeys));
    }
}

} // namespace fg::scene
