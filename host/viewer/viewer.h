#pragma once
// The interactive preview: a window showing the scene rendered progressively by the batch
// renderer itself (render::Renderer, the same passes and shaders), with the mouse and keys of
// view_controls.h. Each camera or setting change restarts at a cheap level (spp 1, at most 4
// rays a lobe, half resolution shown enlarged), then spp 1 at the full ray counts, then the
// settings themselves; one renderer per level is kept until a setting changes.
#include "session/render_flow.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fg::viewer {

struct ViewOptions {
    std::optional<std::filesystem::path> scene; // nullopt: the built-in furball
    session::Overrides overrides;
    session::ModeOptions mode;
    bool validation = false;
    uint32_t width = 0, height = 0; // 0: the scene's resolution scaled to fit 640 x 480
    std::filesystem::path screenshot = "furgather-view"; // BASE-N.exr and BASE-N.png
    std::optional<std::filesystem::path> script;
};

// Runs until the window closes. Returns the exit code; throws like the render command.
int run_viewer(const ViewOptions& options, std::FILE* out, std::FILE* err);

// The scene JSON (one line) that makes `furgather render` render this camera and settings:
// "camera" and "render" complete (they replace the scene's), "occlusion" and "hair_material"
// with the keys the viewer changes (the settings table's with a flag; merged into the scene's).
std::string view_json(const scene::Scene& sc, const render::CameraDesc& camera);

} // namespace fg::viewer
