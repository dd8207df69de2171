#include "cli/render_command.h"

#include "session/command_flags.h"
#include "session/render_flow.h"
#include "cli/render_stats.h"
#include "core/error.h"
#include "core/ms_since.h"
#include "image/atomic_file.h"
#include "render/renderer.h"
#include "render/scene_to_render.h"
#include "scene/overrides.h"
#include "vk/context.h"

#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string_view>
#include <unistd.h>

namespace fg::cli {

using session::ModeOptions;
using session::prepare_render;
using session::scene_with_overrides;
using session::write_frame_files;

std::string render_usage() {
    return "usage: furgather render [SCENE.json] [-o OUT.exr] [--preview OUT.png] [options]\n"
           "  SCENE.json            default: the built-in furball (scenes/furball.json)\n"
           "  -o, --output PATH     OpenEXR output, a name ending in .exr (default: render.exr); a\n"
           "                        frame range writes PATH with the frame number before the\n"
           "                        extension (out.0001.exr)\n"
           "  --preview PATH        also a tone-mapped sRGB PNG of the beauty (a name ending in .png)\n"
           "  --frames A-B          render frames A to B (or one frame N) of the camera's animation,\n"
           "                        integers in [-1000000, 1000000] (default: the scene's)\n" +
           session::mode_usage() +
           "  --validation          run with the Vulkan validation layers (slow)\n"
           "  --quiet               no progress or summary on stderr\n"
           "  --stats PATH          also a JSON file (a name ending in .json) of each frame's settings,\n"
           "                        wall and per-pass GPU times and counters, for tools/bench\n"
           "  --random-rays         each shading point draws its own rays, salted by the frame number,\n"
           "                        instead of its strand's canonical set: an independent estimate\n"
           "                        (two references differing only in this measure their noise)\n"
           "  settings, overriding the scene file's (docs/scene-format.md), with its limits:\n" +
           scene::overrides_usage() +
           "  Files are written complete or not at all (a temporary file renamed into place).\n"
           "  exit codes: 0 success, 2 bad usage or input (an unwritable output included),\n"
           "  3 device failure (out of device memory, a device limit, device loss)\n";
}

namespace {

struct RenderArgs {
    std::optional<std::filesystem::path> scene;
    std::filesystem::path output = "render.exr";
    std::optional<std::filesystem::path> preview;
    std::optional<std::pair<int, int>> frames;
    ModeOptions mode; // --reference, --reference-rays, --skin-rays
    bool validation = false;
    bool quiet = false;
    std::optional<std::filesystem::path> stats;
    bool random_rays = false;
    session::Overrides overrides;
};

std::filesystem::path frame_path(const std::filesystem::path& base, int frame, bool sequence) {
    if (!sequence) return base;
    char num[16];
    std::snprintf(num, sizeof(num), ".%04d", frame);
    std::filesystem::path p = base;
    p.replace_filename(base.stem().string() + num + base.extension().string());
    return p;
}

// The frame numbers a scene file accepts (scene_json.cpp's camera.frames).
constexpr int kMaxFrame = 1'000'000;

// The render command's own flags; with the shared ones (session/command_flags.h), what "did
// you mean" chooses from.
constexpr std::array<std::string_view, 8> kFlags = {
    "output", "preview", "frames", "validation", "quiet", "help", "stats", "random-rays"};

// "A-B", "N", with negative frames allowed ("-5--1"), each in [-kMaxFrame, kMaxFrame].
std::pair<int, int> parse_frames(const std::string& v) {
    auto bad = [&]() -> UsageError {
        return UsageError("--frames: expected A-B with A <= B (or one frame N), integers in [" +
                          std::to_string(-kMaxFrame) + ", " + std::to_string(kMaxFrame) +
                          "], got '" + v + "'");
    };
    const char* p = v.data();
    const char* end = v.data() + v.size();
    auto number = [&](int& out) {
        const auto [next, ec] = std::from_chars(p, end, out);
        if (ec != std::errc() || out < -kMaxFrame || out > kMaxFrame) throw bad();
        p = next;
    };
    int a = 0;
    number(a);
    int b = a;
    if (p != end) {
        if (*p != '-') throw bad();
        ++p;
        number(b);
    }
    if (p != end || b < a) throw bad();
    return {a, b};
}

// Case-insensitive: "OUT.EXR" is as good as "out.exr".
bool has_extension(const std::filesystem::path& p, std::string_view ext) {
    const std::string e = p.extension().string();
    if (e.size() != ext.size()) return false;
    for (std::size_t i = 0; i < e.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(e[i])) != ext[i]) return false;
    return true;
}

RenderArgs parse(const std::vector<std::string>& args) {
    RenderArgs r;
    auto value = [&](std::size_t& i) -> const std::string& { return session::flag_value(args, i); };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (session::read_shared_flag(args, i, r.mode, r.overrides)) continue;
        if (a == "-o" || a == "--output") r.output = value(i);
        else if (a == "--preview") r.preview = value(i);
        else if (a == "--quiet") r.quiet = true;
        else if (a == "--stats") r.stats = value(i);
        else if (a == "--random-rays") r.random_rays = true;
        else if (a == "--validation") r.validation = true;
        else if (a == "--frames") r.frames = parse_frames(value(i));
        else if (a.starts_with("-") && a.size() > 1) {
            session::unknown_option("render", a, kFlags);
        } else if (!r.scene) {
            r.scene = a;
        } else {
            throw UsageError("render: one scene file, got a second: '" + a + "'");
        }
    }
    // The writers pick the format by flag, not by name: a mismatched name would mislead.
    if (!has_extension(r.output, ".exr"))
        throw UsageError("-o: the output is OpenEXR and its name must end in .exr, got '" +
                         r.output.string() + "'");
    if (r.preview && !has_extension(*r.preview, ".png"))
        throw UsageError("--preview: the preview is a PNG and its name must end in .png, got '" +
                         r.preview->string() + "'");
    if (r.stats && !has_extension(*r.stats, ".json"))
        throw UsageError("--stats: the statistics are JSON and their name must end in .json, got '" +
                         r.stats->string() + "'");
    return r;
}

// Every file a render will write, checked before any work so a bad path fails in milliseconds.
// The frames of a sequence share one directory: the full check (which creates a probe file)
// runs once per output, later frames only need their own name to be free of a directory.
void check_outputs(const RenderArgs& args, int first, int last, bool sequence) {
    std::vector<std::filesystem::path> bases{args.output};
    if (args.preview) bases.push_back(*args.preview);
    if (args.stats) image::check_writable(*args.stats); // one file for all frames
    for (const auto& base : bases) {
        image::check_writable(frame_path(base, first, sequence));
        for (int f = first + 1; sequence && f <= last; ++f) {
            const std::filesystem::path p = frame_path(base, f, sequence);
            std::error_code ec;
            if (std::filesystem::exists(std::filesystem::symlink_status(p, ec)))
                image::check_writable(p);
        }
    }
}

void print_summary(std::FILE* err, const render::FrameStats& s, const vk::Context& ctx,
                   const StatsRun& run) {
    std::fprintf(err, "furgather: frame in %.1f ms wall (host planning %.1f ms)\n", s.wall_ms,
                 s.plan_ms);
    double gpu_total = 0.0;
    for (const auto& p : s.passes) gpu_total += p.milliseconds;
    for (const auto& p : s.passes)
        std::fprintf(err, "  %-18s %9.2f ms\n", p.label.c_str(), p.milliseconds);
    std::fprintf(err, "  %-18s %9.2f ms\n", "all passes", gpu_total);
    const auto& c = s.counters;
    std::fprintf(err, "  rays traced        %llu gather, %llu skin shading; gather rays not "
                      "traced: %llu skipped (transmittance < 1e-4), %llu skin tests culled "
                      "(proved to miss); %llu gather and skin shading rays proved blocked by the skin "
                      "(into its inner ball)\n",
                 (unsigned long long)c.gather_rays, (unsigned long long)c.skin_shading_rays,
                 (unsigned long long)c.skipped_rays, (unsigned long long)c.culled_rays,
                 (unsigned long long)c.proved_rays);
    std::fprintf(err, "  samples            %llu on hair, %llu on skin\n",
                 (unsigned long long)c.hair_samples, (unsigned long long)c.skin_samples);
    std::fprintf(err, "  cache points       %u allocated (%u diffuse, %u specular), %u requested, "
                      "%llu gathered\n",
                 s.diffuse_entries + s.specular_entries, s.diffuse_entries, s.specular_entries,
                 s.requested_entries,
                 (unsigned long long)(c.diffuse_gathered + c.specular_gathered));
    std::fprintf(err, "  strands            %u (%zu guides, %zu children), %u culled (outside the frame)\n",
                 s.strands, run.guide_strands, run.child_strands, s.culled_strands);
    std::string skipped;
    if (!s.skin_pass) skipped += "skin passes (no skin); ";
    if (!s.specular) skipped += "specular gathers (no specular rays or Ks = 0); ";
    if (!s.gather_pass) skipped += "cache passes (reference mode or no hair); ";
    if (s.culled_strands) skipped += "cache points of strands outside the frame; ";
    if (s.counters.skipped_rays) skipped += "rays through nearly opaque fur; ";
    if (s.counters.culled_rays) skipped += "skin tests of rays that cannot hit it; ";
    if (s.counters.proved_rays) skipped += "skin tests of rays that must hit it; ";
    if (!skipped.empty()) skipped.resize(skipped.size() - 2); // the last "; "
    std::fprintf(err, "  skipped work       %s\n",
                 skipped.empty() ? "none: the scene uses every pass" : skipped.c_str());
    std::fprintf(err, "  peak device memory %.1f MiB on %s\n",
                 double(s.peak_device_bytes) / (1024.0 * 1024.0), ctx.info().name.c_str());
}

} // namespace

int render_command(const std::vector<std::string>& argv, std::FILE* out, std::FILE* err) {
    (void)out;
    const RenderArgs args = parse(argv);
    const auto t0 = std::chrono::steady_clock::now();
    auto say = [&](const char* msg) {
        if (!args.quiet) std::fprintf(err, "furgather: %s\n", msg);
    };

    scene::Scene sc = scene_with_overrides(args.scene, args.overrides);
    int first = sc.camera.first_frame, last = sc.camera.last_frame;
    if (args.frames) std::tie(first, last) = *args.frames;
    const bool sequence = last > first;
    check_outputs(args, first, last, sequence);

    say("loading and preparing the scene");
    const ModeOptions& mode = args.mode;
    const auto load_start = std::chrono::steady_clock::now();
    std::unique_ptr<render::RenderSetup> setup = prepare_render(sc, mode, err);
    StatsRun run{{}, {}, mode.reference, args.random_rays, mode.skin_rays};
    run.load_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
    run.guide_strands = setup->prep.guide_strands;
    run.child_strands = setup->prep.child_strands;
    run.hair_points = setup->prep.points_out;
    for (const scene::ChildStats& c : sc.child_stats) run.children_seconds += c.seconds;

    if (args.random_rays) setup->quality.random_rays_per_frame = true;
    std::vector<FrameRecord> records;

    vk::ContextOptions options;
    options.validation = args.validation;
    options.print_device = !args.quiet;
    const auto t_device = std::chrono::steady_clock::now();
    vk::Context ctx(options);
    run.device = ctx.info().name;
    run.setup.device_ms = ms_since(t_device);
    render::Renderer renderer(ctx, setup->scene, setup->quality);
    run.setup.renderer = renderer.setup_stats();
    if (!args.quiet) {
        const SetupTimes& t = run.setup;
        const render::SetupStats& r = t.renderer;
        std::fprintf(err, "furgather: set up in %.0f ms: scene %.0f, device %.0f, skin BVH %.0f, "
                          "culling masks %.0f, hair BVH %.0f, auto layer %.0f, pipelines %.0f\n",
                     run.load_ms() + t.device_ms + r.total_ms, run.load_ms(), t.device_ms, r.skin_ms,
                     r.cull_masks_ms, r.hair_bvh_ms, r.auto_layer_ms, r.pipelines_ms);
    }

    const int frames = last - first + 1;
    for (int f = first; f <= last; ++f) {
        if (!args.quiet)
            std::fprintf(err, "furgather: rendering frame %d (%d of %d)\n", f, f - first + 1, frames);
        // A progress bar on a terminal; logs (not a TTY) get only the per-frame lines.
        const bool bar = !args.quiet && isatty(fileno(err));
        render::Frame frame = renderer.render(render::camera_for_frame(sc, f), f, [&](double done) {
            if (!bar) return;
            const int width = 40, filled = int(done * width + 0.5);
            std::fprintf(err, "\r  frame %d [%s%s] %3d%%", f, std::string(filled, '#').c_str(),
                         std::string(width - filled, ' ').c_str(), int(done * 100.0 + 0.5));
            if (done >= 1.0) std::fputc('\n', err);
            std::fflush(err);
        });
        // A render the validation layers objected to is not written: exit 3, no file.
        if (ctx.validation_message_count() > 0)
            throw DeviceError(std::to_string(ctx.validation_message_count()) +
                              " Vulkan validation message(s) (see above)");
        const std::optional<std::filesystem::path> preview =
            args.preview ? std::optional(frame_path(*args.preview, f, sequence)) : std::nullopt;
        write_frame_files(frame, frame_path(args.output, f, sequence), preview, sc, mode, ctx, f,
                          err);
        if (!args.quiet) print_summary(err, frame.stats, ctx, run);
        records.push_back({f, frame.stats});
    }
    if (args.stats)
        write_render_stats(*args.stats, session::rendered_settings(sc, mode), run, records);
    if (!args.quiet)
        std::fprintf(err, "furgather: wrote %s%s%s in %.2f s\n",
                     frame_path(args.output, first, sequence).c_str(), sequence ? " .. " : "",
                     sequence ? frame_path(args.output, last, sequence).c_str() : "",
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
}

} // namespace fg::cli
