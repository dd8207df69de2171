#pragma once
// The steps `furgather render` and `furgather view` share, so that the viewer shows what a batch
// render of the same settings writes: the scene with its command-line overrides, the render
// setup with the mode options, and the files of one rendered frame. The session layer: cli/ and
// viewer/ both use it, neither uses the other.
#include "render/renderer.h"
#include "render/scene_to_render.h"
#include "scene/scene.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fg::vk {
class Context;
}

namespace fg::session {

// Settings of the command line that are not scene fields.
struct ModeOptions {
    bool reference = false;        // no cache, every hair sample gathers
    uint32_t reference_rays = 256; // per lobe and sample in reference mode
    uint32_t skin_rays = 16;
};

// The settings given on the command line: (flag without the dashes, value), in order.
using Overrides = std::vector<std::pair<std::string, std::string>>;

// The scene file's description (nullopt: the built-in furball) with the `--key value` overrides
// applied; assets are not loaded yet.
scene::Scene scene_with_overrides(const std::optional<std::filesystem::path>& file,
                                  const Overrides& overrides);

// Loads the assets (warnings printed on `err`) and builds the render setup with `mode` applied.
std::unique_ptr<render::RenderSetup> prepare_render(scene::Scene& sc, const ModeOptions& mode,
                                                    std::FILE* err);

// The scene's settings as a frame renders them: `mode` applied (reference: no cache,
// reference_rays per lobe); the assets are left out. What the stats and the EXR header report.
scene::Scene rendered_settings(const scene::Scene& sc, const ModeOptions& mode);

// The scene's materials, occlusion and quality into `setup` again, then `mode` on top: after a
// setting of `sc` changed (the viewer's keys).
void apply_settings(const scene::Scene& sc, const ModeOptions& mode, render::RenderSetup& setup);

// Writes `frame` as OpenEXR at `exr` (every channel, the furgather/* attributes) and, when
// given, the tone-mapped PNG preview at `png`; warns on `err` about clamped or NaN samples.
void write_frame_files(const render::Frame& frame, const std::filesystem::path& exr,
                       const std::optional<std::filesystem::path>& png, const scene::Scene& sc,
                       const ModeOptions& mode,
                       const vk::Context& ctx, int frame_number, std::FILE* err);

} // namespace fg::session
