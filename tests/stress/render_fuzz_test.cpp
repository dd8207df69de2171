// The seeded scene fuzzer (issue 6): random but valid scenes (scene_fuzzer.h), each rendered
// tiny through all six passes, every frame checked by frame_checks.h; no validation message,
// no exception but a documented InputError. Environment:
//   FURGATHER_STRESS_SEED    the sequence (default below; a failure prints its seed and index)
//   FURGATHER_STRESS_SCENES  how many scenes (default kDefaultScenes, sized for CI's budget)
//   FURGATHER_STRESS_INDEX   run only this scene of the sequence (to reproduce a failure)
//   FURGATHER_STRESS_VERBOSE 1: print each scene's time on stderr
#include "core/error.h"
#include "gpu.h"
#include "stress/frame_checks.h"
#include "stress/scene_fuzzer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace fg::test::stress {
namespace {

constexpr uint64_t kDefaultSeed = 20261215;
// Scenes in the default run (4 frames each). Measured on lavapipe, 2 shared cores: about 0.8 s
// a scene, nearly all of it the Renderer's setup (pipelines; frames are 0.03 s): 150 scenes in
// 118 s. 100 keeps the whole stress program near 1.5 minutes.
constexpr uint32_t kDefaultScenes = 100;

uint64_t env_u64(const char* name, uint64_t fallback) {
    const char* v = std::getenv(name);
    if (!v || !*v) return fallback;
    char* end = nullptr;
    const unsigned long long x = std::strtoull(v, &end, 0);
    if (*end != '\0') {
        ADD_FAILURE() << name << "=" << v << " is not a number";
        return fallback;
    }
    return x;
}

class RenderFuzz : public GpuTest {};

TEST_F(RenderFuzz, RandomScenesRenderFiniteValuesInsideTheirPhysicalRange) {
    const uint64_t seed = env_u64("FURGATHER_STRESS_SEED", kDefaultSeed);
    const uint64_t count = env_u64("FURGATHER_STRESS_SCENES", kDefaultScenes);
    const uint64_t only = env_u64("FURGATHER_STRESS_INDEX", ~0ull);
    const bool verbose = env_u64("FURGATHER_STRESS_VERBOSE", 0) != 0; // each scene's time
    const uint64_t first = only == ~0ull ? 0 : only, last = only == ~0ull ? count : only + 1;
    std::printf("fuzzing scenes %llu..%llu of seed %llu\n", (unsigned long long)first,
                (unsigned long long)last - 1, (unsigned long long)seed);
    const auto t0 = std::chrono::steady_clock::now();
    uint32_t failures = 0, rendered = 0, no_hair = 0, frames = 0;
    uint64_t hair_samples = 0, skin_samples = 0;
    double setup_s = 0.0, render_s = 0.0; // Renderer construction (uploads, pipelines), frames
    double slowest_s = 0.0;
    std::string slowest;
    std::map<std::string, uint32_t> input_errors;
    for (uint64_t i = first; i < last && failures < 10; ++i) {
        const uint32_t index = uint32_t(i);
        auto reproduce = [&] {
            return "FURGATHER_STRESS_SEED=" + std::to_string(seed) +
                   " FURGATHER_STRESS_INDEX=" + std::to_string(index);
        };
        std::unique_ptr<FuzzScene> f;
        try {
            f = make_fuzz_scene(seed, index);
        } catch (const std::exception& e) {
            ADD_FAILURE() << reproduce() << ": the scene could not be built: " << e.what();
            ++failures;
            continue;
        }
        const uint64_t messages = ctx().validation_message_count();
        const auto s0 = std::chrono::steady_clock::now();
        std::vector<std::string> problems;
        std::string where = "renderer setup";
        try {
            const auto c0 = std::chrono::steady_clock::now();
            render::Renderer r(ctx(), f->scene, f->quality);
            const auto c1 = std::chrono::steady_clock::now();
            setup_s += std::chrono::duration<double>(c1 - c0).count();
            FrameBounds b;
            b.environment_max = f->environment.max_radiance();
            b.kd = f->scene.hair_material.kd;
            b.ks = f->scene.hair_material.ks;
            b.skin_albedo = f->scene.skin_albedo;
            b.strands = uint32_t(f->hair.strand_count());
            b.spp = f->quality.spp;
            for (std::size_t k = 0; k < f->cameras.size(); ++k) {
                where = f->camera_descriptions[k];
                const auto r0 = std::chrono::steady_clock::now();
                const render::Frame frame = r.render(f->cameras[k]);
                const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
                render_s += dt;
                if (dt > slowest_s) {
                    slowest_s = dt;
                    slowest = reproduce() + " " + f->camera_descriptions[k];
                }
                for (const std::string& p : check_frame(frame, b))
                    problems.push_back(f->camera_descriptions[k] + ": " + p);
                hair_samples += frame.stats.counters.hair_samples;
                skin_samples += frame.stats.counters.skin_samples;
                ++frames;
            }
            ++rendered;
            no_hair += f->hair.strand_count() == 0 ? 1 : 0;
        } catch (const InputError& e) {
            ++input_errors[e.what()]; // documented refusals: counted and listed below
        } catch (const std::exception& e) {
            problems.push_back(where + ": exception: " + e.what());
        }
        if (verbose)
            std::fprintf(stderr, "scene %u: %.2f s\n", index,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count());
        if (ctx().validation_message_count() != messages)
            problems.push_back("validation messages (see above)");
        if (problems.empty()) continue;
        ++failures;
        std::string list;
        for (const std::string& p : problems) list += "\n  " + p;
        ADD_FAILURE() << reproduce() << "\n  scene: " << f->description << list;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%u scenes rendered (%u without hair) in %u frames, %llu hair and %llu skin "
                "samples, %.1f s (renderer setup %.1f s, frames %.1f s)\n",
                rendered, no_hair, frames, (unsigned long long)hair_samples, (unsigned long long)skin_samples,
                seconds, setup_s, render_s);
    std::printf("slowest frame %.2f s: %s\n", slowest_s, slowest.c_str());
    for (const auto& [message, n] : input_errors)
        std::printf("  refused as bad input %u time(s): %s\n", n, message.c_str());
    // The draws must reach the renderer: a generator that only produced refused scenes (or only
    // empty ones) would pass every check without testing anything.
    if (last - first >= 50) {
        EXPECT_GE(rendered, (last - first) * 9 / 10);
        EXPECT_GT(hair_samples, 0u);
        EXPECT_GT(skin_samples, 0u);
    }
}

} // namespace
} // namespace fg::test::stress
