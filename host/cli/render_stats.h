#pragma once
// `furgather render --stats PATH.json`: the settings, timings and counters of each rendered
// frame in a machine-readable file (tools/bench reads it), written complete or not at all.
#include "render/renderer.h"
#include "scene/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace fg::cli {

// Host wall times before the first frame (ms), after the scene's load (StatsRun::load_seconds).
struct SetupTimes {
    double device_ms = 0.0; // the Vulkan instance and device
    render::SetupStats renderer;
};

struct StatsRun {
    std::string device;
    SetupTimes setup;
    bool reference = false;
    bool random_rays = false;
    uint32_t skin_rays = 0;
    // The hair as prepared: guides and generated children apart, and the host's time to load the
    // scene (children and strand preparation included) and to generate the children alone.
    std::size_t guide_strands = 0, child_strands = 0, hair_points = 0;
    double load_seconds = 0, children_seconds = 0; // load: scene files, groom growth and prep
    double load_ms() const { return load_seconds * 1000.0; }
};

struct FrameRecord {
    int frame = 0;
    render::FrameStats stats;
};

// Writes `path` atomically (image/atomic_file.h); throws InputError naming the file. `sc`: the
// settings as rendered (session::rendered_settings: the mode applied).
void write_render_stats(const std::filesystem::path& path, const scene::Scene& sc,
                        const StatsRun& run, const std::vector<FrameRecord>& frames);

} // namespace fg::cli
