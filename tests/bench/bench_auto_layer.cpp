// The default furball's auto layer on the host, piece by piece (docs/benchmarks.md, "Set-up,
// fourth round"): the grid bake, the host hair BVH and the calibration against it, each run
// `reps` times on the scene `furgather render` prepares, best and median wall time with the
// process's CPU time beside it (on a machine others share, CPU seconds move less than wall).
// The hair as the renderer bakes it: moved to the centre of its bounds (render/gpu_scene.cpp).
// usage: furgather_bench_auto_layer [reps] [all|grid] [threads] (default 5 all 0; grid: the bake
// alone; threads: the bake's and calibration's, 0 one per hardware thread)
#include "bvh/segment_bvh.h"
#include "bvh/triangle_bvh.h"
#include "render/gpu_scene.h"
#include "render/layer_calibration.h"
#include "render/occlusion_grid.h"
#include "render/scene_to_render.h"
#include "render/scene_upload.h"
#include "render_layout.h"
#include "session/render_flow.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace fg;

double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// FNV-1a 64 of a vector's bytes: to compare builds' results to the bit.
template <class T> unsigned long long digest(const std::vector<T>& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    unsigned long long h = 0xcbf29ce484222325ull;
    for (std::size_t i = 0; i < v.size() * sizeof(T); ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

void measure(const char* name, int reps, const std::function<void()>& f) {
    std::vector<double> wall, cpu;
    for (int i = 0; i < reps; ++i) {
        const double c0 = cpu_seconds();
        const auto t0 = std::chrono::steady_clock::now();
        f();
        wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        cpu.push_back(cpu_seconds() - c0);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    std::printf("%-12s wall best %6.0f ms, median %6.0f ms; cpu best %6.0f ms, median %6.0f ms\n", name,
                1e3 * wall.front(), 1e3 * wall[wall.size() / 2], 1e3 * cpu.front(), 1e3 * cpu[cpu.size() / 2]);
}

} // namespace

int main(int argc, char** argv) {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const unsigned threads = argc > 3 ? unsigned(std::max(0, std::atoi(argv[3]))) : 0u;
    scene::Scene sc = session::scene_with_overrides(std::nullopt, {});
    const std::unique_ptr<render::RenderSetup> setup = session::prepare_render(sc, {}, stderr);
    render::HairArrays hair = setup->hair;
    scene::Mesh skin = setup->skin;
    const glm::vec3 origin = render::render_origin(hair, &skin); // as GpuScene shifts them
    render::shift_by(hair, &skin, origin);
    const bvh::Bvh skin_bvh = bvh::build_triangle_bvh(skin);

    render::OcclusionGrid grid;
    measure("grid bake", reps, [&] { grid = render::bake_occlusion_grid(hair, &skin, setup->layer_thickness, threads); });
    std::printf("grid: %zu bricks, voxel %.4g, digests %016llx %016llx\n",
                grid.texels.size() / (gpu::kLayerBrickSide * gpu::kLayerBrickSide * gpu::kLayerBrickSide), grid.voxel,
                digest(grid.brick_index), digest(grid.texels));
    if (argc > 2 && std::string(argv[2]) == "grid") return 0;
    const scene::Groom groom = render::groom_of(hair);
    bvh::Bvh hair_bvh;
    measure("hair BVH", reps, [&] {
        hair_bvh = bvh::build_segment_bvh(render::groom_of(hair), bvh::segment_build_options(),
                                          render::kCalibrationSegmentsPerBox);
    });
    render::CalibrationOptions o;
    o.threads = threads;
    render::LayerCalibration cal;
    measure("calibration", reps, [&] {
        cal = render::calibrate_layer(hair, groom, hair_bvh, grid, &skin, &skin_bvh, o);
    });
    std::printf("calibration: %llu rays, points %.0f ms, digest %016llx\n", (unsigned long long)cal.traced,
                1e3 * cal.points_seconds, digest(cal.omega));
    return 0;
}
