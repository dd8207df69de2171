#include "viewer/view_command.h"

#include "session/command_flags.h"
#include "core/error.h"

#ifdef FURGATHER_HAVE_GLFW
#include "viewer/view_controls.h"
#include "viewer/viewer.h"
#endif

#include <array>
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
    "  and the mode options and settings of 'furgather render' (its --help gives their values,\n"
    "  ranges and defaults):\n";

// The view command's own flags; with the shared ones, what "did you mean" chooses from.
constexpr std::array<std::string_view, 5> kFlags = {"size", "screenshot", "script", "validation", "help"};

// The flags it shares with render (session/command_flags.h), wrapped: "  --reference, ...".
std::string shared_flag_list() {
    std::string out, line = " ";
    for (std::string_view k : session::shared_flags()) {
        const std::string item = " --" + std::string(k) + ",";
        if (line.size() + item.size() > 92) out += line + "\n", line = " ";
        line += item;
    }
    line.back() = '\n';
    return out + line;
}

} // namespace

std::string view_usage() {
    std::string usage = std::string(kViewUsage) + shared_flag_list() +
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
    auto value = [&](std::size_t& i) -> const std::string& { return session::flag_value(args, i); };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (session::read_shared_flag(args, i, o.mode, o.overrides)) continue;
        if (a == "--validation") o.validation = true;
        else if (a == "--screenshot") o.screenshot = value(i);
        else if (a == "--script") o.script = value(i);
        else if (a == "--size") {
            const std::string& v = value(i);
            const auto x = v.find('x');
            if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + v + "'");
            o.width = session::parse_count("--size", v.substr(0, x), 1, 8192);
            o.height = session::parse_count("--size", v.substr(x + 1), 1, 8192);
        } else if (a.starts_with("-") && a.size() > 1) {
            session::unknown_option("view", a, kFlags);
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
