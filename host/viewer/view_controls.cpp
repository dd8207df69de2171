#include "viewer/view_controls.h"

#include "core/error.h"
#include "scene/overrides.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fg::viewer {

const char* const kViewKeys =
    "keys:\n"
    "  mouse: left drag orbits, right (or shift+left) drag pans, the wheel zooms\n"
    "  1..7        show beauty, diffuse, specular, depth, coverage, strand id, cache points\n"
    "              per pixel (heat map)\n"
    "  C           cache on/off          O  occlusion volumetric > raytraced > none\n"
    "  L           lobes cone-shell <> kajiya-kay\n"
    "  A / shift+A spp up / down (squares: 1, 4, 9, ..)\n"
    "  D / shift+D diffuse rays x2 / /2  S / shift+S  specular rays x2 / /2\n"
    "  ] / [       diffuse cache density coarser / finer (pixels per point x2 / /2)\n"
    "  } / {       (shift) the same for the specular cache\n"
    "  R           reset the camera      P  screenshot: EXR + PNG, and the scene JSON\n"
    "  H           this list             Q or Esc  close\n";

const char* shown_name(Shown s) {
    switch (s) {
    case Shown::Beauty: return "beauty";
    case Shown::Diffuse: return "diffuse";
    case Shown::Specular: return "specular";
    case Shown::Depth: return "depth";
    case Shown::Coverage: return "coverage";
    case Shown::StrandId: return "strand id";
    case Shown::CachePoints: return "cache points";
    }
    return "?";
}

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v);
    return buf;
}

// apply_override, with a refused value reported instead of thrown.
unsigned set(scene::Scene& sc, const char* key, const std::string& value, std::string& note) {
    try {
        scene::apply_override(sc, key, value);
    } catch (const InputError& e) {
        note = e.what();
        return kNothing;
    }
    return kSettings;
}

} // namespace

unsigned handle_key(int key, int mods, scene::Scene& sc, ViewControls& controls, std::string& note) {
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    const scene::RenderSettings& r = sc.render;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_7) {
        controls.shown = static_cast<Shown>(key - GLFW_KEY_1);
        return kDisplay;
    }
    switch (key) {
    case GLFW_KEY_C: return set(sc, "cache", r.cache ? "off" : "on", note);
    case GLFW_KEY_O: {
        const scene::OcclusionMode m = sc.occlusion.mode;
        return set(sc, "occlusion",
                   m == scene::OcclusionMode::Volumetric  ? "raytraced"
                   : m == scene::OcclusionMode::Raytraced ? "none"
                                                          : "volumetric",
                   note);
    }
    case GLFW_KEY_L:
        return set(sc, "lobes",
                   sc.hair.model == scene::LobeModel::ConeShell ? "kajiya-kay" : "cone-shell", note);
    case GLFW_KEY_A: {
        const int side = int(std::lround(std::sqrt(double(r.spp)))) + (shift ? -1 : 1);
        if (side < 1) return kNothing;
        return set(sc, "spp", std::to_string(side * side), note);
    }
    case GLFW_KEY_D:
        return set(sc, "diffuse-rays",
                   std::to_string(shift ? r.diffuse_rays / 2 : std::max(1u, r.diffuse_rays * 2)), note);
    case GLFW_KEY_S:
        return set(sc, "specular-rays",
                   std::to_string(shift ? r.specular_rays / 2 : std::max(1u, r.specular_rays * 2)),
                   note);
    case GLFW_KEY_RIGHT_BRACKET:
    case GLFW_KEY_LEFT_BRACKET: {
        const double f = key == GLFW_KEY_RIGHT_BRACKET ? 2.0 : 0.5;
        return shift ? set(sc, "specular-density", number(r.specular_density * f), note)
                     : set(sc, "diffuse-density", number(r.diffuse_density * f), note);
    }
    case GLFW_KEY_R: return kResetCamera | kCamera;
    case GLFW_KEY_P: return kScreenshot;
    case GLFW_KEY_H: return kHelp;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: return kClose;
    default: return kNothing;
    }
}

std::string settings_line(const scene::Scene& sc, const ViewControls& controls) {
    const scene::RenderSettings& r = sc.render;
    const char* occ = sc.occlusion.mode == scene::OcclusionMode::Volumetric  ? "volumetric"
                      : sc.occlusion.mode == scene::OcclusionMode::Raytraced ? "raytraced"
                                                                             : "no occlusion";
    return std::string(shown_name(controls.shown)) + " | cache " + (r.cache ? "on" : "off") +
           " | " + occ + " | " +
           (sc.hair.model == scene::LobeModel::ConeShell ? "cone-shell" : "kajiya-kay") +
           " | spp " + std::to_string(r.spp) + ", rays " + std::to_string(r.diffuse_rays) + "/" +
           std::to_string(r.specular_rays) + ", density " + number(r.diffuse_density) + "/" +
           number(r.specular_density) + " px";
}

} // namespace fg::viewer
