#include "viewer/view_command.h"

#include "session/render_flow.h"
#include "core/error.h"
#include "scene/overrides.h"

#ifdef FURGATHER_HAVE_GLFW
#include "viewer/view_controls.h"
#include "viewer/viewer.h"
#endif

#include <charconv>
#include <string_view>

namespace fg::viewer {

namespace {

const char* const kViewUsage =
    "usage: furgather view [SCENE.json] [options]\n"
    "  An interactive preview in a window (GLFW, Vulkan swapchain), rendered by the same\n"
    "  passes as 'furgather render', progressively: a cheap image at once (spp 1, at most 4\n"
    "  rays a lobe, half resolution), then spp 1 at the full ray counts, then the settings.\n"
    "  SCENE.json            default: the built-in furball\n"
    "  --size WxH            the window (default: the scene's resolution scaled to fit\n"
    "                        640x480); the view renders at the window's size\n"
    "  --screenshot BASE     the P key writes BASE-1.exr and BASE-1.png, then BASE-2, ..\n"
    "                        (default: furgather-view) and prints the view's scene JSON\n"
    "  --script FILE         scripted input (keys, drags, resize, close; docs/viewer.md)\n"
    "  --validation          the Vulkan validation layers; any message makes the exit code 3\n"
    "  --reference, --reference-rays N, --skin-rays N, and the settings: as for\n"
    "  'furgather render' (its --help gives their values, ranges and defaults):\n";

// The settings' flags, from the settings table, wrapped: "  --lobes, --occlusion, ...".
std::string settings_flags() {
    std::string out, line = " ";
    for (std::string_view k : scene::override_keys()) {
        const std::string item = " --" + std::string(k) + ",";
        if (line.size() + item.size() > 92) out += line + "\n", line = " ";
        line += item;
    }
    line.back() = '\n';
    return out + line;
}

} // namespace

std::string view_usage() {
    std::string usage = std::string(kViewUsage) + settings_flags() +
                        "  No display, no surface support or no GLFW: one line and exit code 2.\n";
#ifdef FURGATHER_HAVE_GLFW
    return usage + view_keys();
#else
    return usage + "  (this build has no GLFW: the viewer is unavailable)\n";
#endif
}

int view_command(const std::vector<std::string>& args, std::FILE* out, std::FILE* err) {
#ifndef FURGATHER_HAVE_GLFW
    (void)args;
    (void)out;
    (void)err;
    throw InputError("view: this furgather was built without GLFW (install libglfw3-dev and rebuild)");
#else
    ViewOptions o;
    auto value = [&](std::size_t& i) -> const std::string& {
        if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
        return args[++i];
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--validation") o.validation = true;
        else if (a == "--reference") o.mode.reference = true;
        else if (a == "--reference-rays") o.mode.reference_rays = session::parse_count(a, value(i), 1, 65536);
        else if (a == "--skin-rays") o.mode.skin_rays = session::parse_count(a, value(i), 0, 65536);
        else if (a == "--screenshot") o.screenshot = value(i);
        else if (a == "--script") o.script = value(i);
        else if (a == "--size") {
            const std::string& v = value(i);
            const auto x = v.find('x');
            if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + v + "'");
            o.width = session::parse_count("--size", v.substr(0, x), 1, 8192);
            o.height = session::parse_count("--size", v.substr(x + 1), 1, 8192);
        } else if (a.starts_with("--")) {
            const std::string key = a.substr(2);
            bool known = false;
            for (std::string_view k : scene::override_keys()) known = known || k == key;
            if (!known)
                throw UsageError("view: unknown option '" + a + "' ('furgather view --help' lists them)");
            o.overrides.emplace_back(key, value(i));
        } else if (a.starts_with("-") && a.size() > 1) {
            throw UsageError("view: unknown option '" + a + "' ('furgather view --help' lists them)");
        } else if (!o.scene) {
            o.scene = a;
        } else {
            throw UsageError("view: one scene file, got a second: '" + a + "'");
        }
    }
    return run_viewer(o, out, err);
#endif
}

} // namespace fg::viewer
