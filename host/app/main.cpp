// furgather: the command-line entry point (the app layer, the only one above cli/ and viewer/).
// Each subcommand lives in its own file under cli/ (view: viewer/); this file only routes and
// turns exceptions into exit codes (core/error.h).
#include "cli/devices_command.h"
#include "cli/diff_command.h"
#include "cli/inspect_command.h"
#include "cli/render_command.h"
#include "core/error.h"
#include "viewer/view_command.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

const char* kUsage =
    "usage: furgather [--device NAME|INDEX] <command> [options]\n"
    "\n"
    "commands:\n"
    "  render [SCENE]       render a scene (default: the built-in furball) to OpenEXR and PNG;\n"
    "                       'furgather render --help' lists its options\n"
    "  view [SCENE]         an interactive preview window, refined progressively; keys switch\n"
    "                       channels and settings, P writes a screenshot and the camera's\n"
    "                       scene JSON; 'furgather view --help' lists keys and options\n"
    "  diff A.exr REF.exr [REF2.exr ..]\n"
    "                       relative RMSE, mean abs and max error of A against REF (several:\n"
    "                       their mean), and the LDR-FLIP mean of their previews\n"
    "                       [--hair: fully hair-covered pixels only] [--alpha] [--threshold T]\n"
    "                       [--block K: both images as means of K x K pixel blocks (with\n"
    "                       --hair: of their fully covered pixels)]\n"
    "                       [--channels R,G,B] [--heatmap OUT.png: FLIP per pixel]\n"
    "                       [--side-by-side OUT.png: A | REF | FLIP heat map]\n"
    "  devices              list Vulkan devices with their limits; * marks the one used\n"
    "  inspect [SCENE]      what a scene loads to: counts, bounds, dropped items, strand\n"
    "                       preprocessing, BVH statistics, GPU memory (default: built-in furball)\n"
    "\n"
    "options:\n"
    "  --device NAME|INDEX  run on this device (also FURGATHER_DEVICE); default: the best GPU,\n"
    "                       else Mesa's lavapipe on the CPU\n"
    "  --help               this text\n"
    "  --version            the version\n"
    "\n"
    "exit codes: 0 success, 2 bad usage or input (or no Vulkan device), 3 device failure\n";

// The subcommand being run, so a usage error prints that command's usage.
std::string g_command;

int run(std::vector<std::string> args) {
    std::string& command = g_command;
    std::vector<std::string> rest;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            std::fputs(command == "render"  ? fg::cli::render_usage().c_str()
                       : command == "view" ? fg::viewer::view_usage().c_str()
                                           : kUsage,
                       stdout);
            return 0;
        }
        if (a == "--version") {
            std::printf("furgather %s\n", FURGATHER_VERSION);
            return 0;
        }
        if (a == "--device") {
            if (i + 1 == args.size()) throw fg::UsageError("--device needs a NAME or an INDEX");
            // Passed on through the environment so every Context in the process sees it.
            setenv("FURGATHER_DEVICE", args[++i].c_str(), 1);
            continue;
        }
        if (command.empty() && !a.starts_with("-")) {
            command = a;
            continue;
        }
        rest.push_back(a);
    }
    if (command.empty()) throw fg::UsageError("no command given");
    if (command == "devices") {
        if (!rest.empty()) throw fg::UsageError("devices takes no options, got '" + rest[0] + "'");
        return fg::cli::devices_command(stdout);
    }
    if (command == "render") return fg::cli::render_command(rest, stdout, stderr);
    if (command == "view") return fg::viewer::view_command(rest, stdout, stderr);
    if (command == "diff") return fg::cli::diff_command(rest, stdout);
    if (command == "inspect") {
        if (rest.size() > 1 || (rest.size() == 1 && rest[0].starts_with("-")))
            throw fg::UsageError("inspect takes one scene file, got '" + rest.back() + "'");
        return fg::cli::inspect_command(
            rest.empty() ? std::nullopt : std::optional<std::filesystem::path>(rest[0]), stdout,
            stderr);
    }
    throw fg::UsageError("unknown command '" + command + "'");
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const fg::UsageError& e) {
        std::fprintf(stderr, "furgather: %s\n\n%s", e.what(),
                     g_command == "render"  ? fg::cli::render_usage().c_str()
                     : g_command == "view" ? fg::viewer::view_usage().c_str()
                                           : kUsage);
        return fg::kExitInput;
    } catch (const fg::InputError& e) {
        std::fprintf(stderr, "furgather: %s\n", e.what());
        return fg::kExitInput;
    } catch (const fg::DeviceError& e) {
        std::fprintf(stderr, "furgather: %s\n", e.what());
        return e.no_device() ? fg::kExitInput : fg::kExitDevice;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "furgather: internal error: %s\n", e.what());
        return 1;
    }
}
