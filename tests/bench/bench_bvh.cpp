// furgather_bench_bvh: BVH build time, and occlusion (any-hit) rays per second under the chosen
// Vulkan device (lavapipe by default) for the bear's skin and a furball's hair. Not a test:
// run it by hand (docs/benchmarks.md has the commands), with LP_NUM_THREADS=1 and 2.
#include "bench/bench_scenes.h"

#include "bindings.h"
#include "bvh/bvh_stats.h"
#include "bvh/gpu_bvh.h"
#include "bvh/segment_bvh.h"
#include "bvh/traverse.h"
#include "bvh/triangle_bvh.h"
#include "bvh_test_layout.h"
#include "scene/obj_reader.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"
#include "vk/context.h"
#include "vk/pipeline.h"
#include "vk/spirv_registry.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace fg::bench {
namespace {

double seconds_of(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Median of `runs` timings of f.
double median_seconds(int runs, const std::function<void()>& f) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) t.push_back(seconds_of(f));
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

template <class Build> bvh::Bvh timed_build(const char* what, Build&& build) {
    bvh::Bvh result;
    for (uint32_t threads : {1u, 0u}) {
        const double s = median_seconds(5, [&] { result = build(threads); });
        std::printf("  build %-6s threads=%s: %8.1f ms\n", what, threads ? "1" : "all", s * 1e3);
    }
    return result;
}

struct TraceResult {
    double mrays_per_s;
    std::size_t occluded;
};

TraceResult trace(vk::Context& ctx, const bvh::GpuBvh& g, bool hair, const std::vector<BenchRay>& rays) {
    std::vector<vk::Binding> bindings = {
        {gpu::kBvhTestBindingRays, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
        {gpu::kBvhTestBindingResults, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
        {hair ? gpu::kBindingHairNodes : gpu::kBindingSkinNodes, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
        {hair ? gpu::kBindingHairSegments : gpu::kBindingSkinTriangles, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}};
    if (hair) bindings.push_back({gpu::kBindingHairSegmentIds, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER});
    const char* program = hair ? "test_bvh_bench_hair" : "test_bvh_bench_skin";
    vk::ComputePipeline pipeline(ctx, {program, spirv_test::find(program), bindings, {}, sizeof(gpu::BvhTestPush)});
    vk::Buffer ray_buffer(ctx, rays.size() * sizeof(BenchRay), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                          vk::MemoryUse::Device, "bench rays");
    ray_buffer.upload(rays.data(), rays.size() * sizeof(BenchRay));
    vk::TexelView ray_view(ctx, ray_buffer, VK_FORMAT_R32G32B32A32_SFLOAT, "bench rays view");
    vk::Buffer out(ctx, rays.size() * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device,
                   "bench occluded");
    vk::DescriptorSet set(ctx, pipeline);
    set.bind(gpu::kBvhTestBindingRays, ray_view).bind(gpu::kBvhTestBindingResults, out);
    if (hair) {
        set.bind(gpu::kBindingHairNodes, g.nodes).bind(gpu::kBindingHairSegments, g.prims).bind(gpu::kBindingHairSegmentIds, g.ids);
    } else {
        set.bind(gpu::kBindingSkinNodes, g.nodes).bind(gpu::kBindingSkinTriangles, g.prims);
    }
    const uint32_t n = static_cast<uint32_t>(rays.size());
    std::vector<double> ms;
    for (int run = 0; run < 4; ++run) { // the first run includes the LLVM compile: dropped
        vk::CommandBatch batch(ctx, program);
        const double wall = seconds_of([&] {
            batch.dispatch(set, gpu::BvhTestPush{n}, vk::group_count(n, gpu::kBvhTestGroupSize), 1, 1, "trace");
            batch.submit_and_wait();
        });
        const double t = ctx.timestamps_supported() ? batch.timings()[0].milliseconds : wall * 1e3;
        if (run > 0) ms.push_back(t);
    }
    std::sort(ms.begin(), ms.end());
    const auto occluded = out.download_all<uint32_t>();
    std::size_t count = 0;
    for (uint32_t o : occluded) count += o;
    return {static_cast<double>(n) / (ms[ms.size() / 2] * 1e-3) * 1e-6, count};
}

void report(const char* what, const std::vector<BenchRay>& rays, const TraceResult& r, double host_mrays) {
    std::printf("  %-28s %8zu rays  %6.2f%% occluded  %7.3f Mrays/s   (scalar C++, 1 thread: %.3f Mrays/s)\n", what,
                rays.size(), 100.0 * static_cast<double>(r.occluded) / static_cast<double>(rays.size()), r.mrays_per_s,
                host_mrays);
}

template <class AnyHit> double host_mrays(const std::vector<BenchRay>& rays, std::size_t n, AnyHit&& any) {
    n = std::min(n, rays.size());
    std::size_t hits = 0;
    const double s = seconds_of([&] {
        for (std::size_t i = 0; i < n; ++i) hits += any(rays[i]);
    });
    if (hits == n + 1) std::puts(""); // keep the loop
    return static_cast<double>(n) / s * 1e-6;
}

int run(int argc, char** argv) {
    uint32_t skin_rays = 1u << 20, hair_rays = 1u << 18;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--skin-rays") && i + 1 < argc) skin_rays = static_cast<uint32_t>(std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--hair-rays") && i + 1 < argc) hair_rays = static_cast<uint32_t>(std::atoi(argv[++i]));
        else {
            std::fprintf(stderr, "usage: furgather_bench_bvh [--skin-rays N] [--hair-rays N]\n");
            return 2;
        }
    }
    const char* lp = std::getenv("LP_NUM_THREADS");
    std::printf("furgather_bench_bvh: LP_NUM_THREADS=%s\n", lp ? lp : "(unset: one per CPU)");

    const scene::Mesh bear = scene::load_obj(bear_path());
    std::printf("bear skin: %zu triangles\n", bear.triangles.size());
    const bvh::Bvh skin = timed_build("skin", [&](uint32_t threads) {
        bvh::BuildOptions o = bvh::triangle_build_options();
        o.threads = threads;
        return bvh::build_triangle_bvh(bear, o);
    });
    std::printf("  %s\n", bvh::format_stats(bvh::compute_stats(skin, bvh::triangle_build_options())).c_str());

    const scene::Groom fur = furball();
    std::printf("furball: %zu strands, %zu segments\n", fur.strand_count(), fur.points.size() - fur.strand_count());
    const bvh::Bvh hair = timed_build("hair", [&](uint32_t threads) {
        bvh::BuildOptions o = bvh::segment_build_options();
        o.threads = threads;
        return bvh::build_segment_bvh(fur, o);
    });
    std::printf("  %s\n", bvh::format_stats(bvh::compute_stats(hair, bvh::segment_build_options())).c_str());

    vk::ContextOptions options;
    const char* device = std::getenv("FURGATHER_DEVICE");
    options.device_selector = device && *device ? device : "llvmpipe";
    vk::Context ctx(options);
    std::printf("device: %s\n", ctx.info().name.c_str());

    const bvh::GpuBvh skin_gpu = bvh::upload_skin_bvh(ctx, skin, bear, "bear");
    const auto surface = skin_surface_rays(bear, skin_rays / 16, 16);
    const auto gather = strand_gather_rays(bear_hair(bear), skin_rays / 128, 8, 16);
    const auto random = random_rays(bear, skin_rays);
    const auto skin_any = [&](const BenchRay& r) { return bvh::any_hit(skin, bear, bvh::Ray{r.origin, r.dir, r.tmax}); };
    std::printf("occlusion rays (any hit):\n");
    report("bear, from the skin (x16)", surface, trace(ctx, skin_gpu, false, surface), host_mrays(surface, 200000, skin_any));
    report("bear, gather order (x16)", gather, trace(ctx, skin_gpu, false, gather), host_mrays(gather, 200000, skin_any));
    report("bear, random", random, trace(ctx, skin_gpu, false, random), host_mrays(random, 200000, skin_any));

    const bvh::GpuBvh hair_gpu = bvh::upload_hair_bvh(ctx, hair, fur, "furball");
    const auto through = furball_rays(hair_rays);
    const std::vector<uint32_t> strand_of = bvh::strand_of_points(fur);
    const auto hair_any = [&](const BenchRay& r) {
        return bvh::any_hit(hair, fur, strand_of, bvh::Ray{r.origin, r.dir, r.tmax}, r.ignore_strand);
    };
    report("furball, through the fur", through, trace(ctx, hair_gpu, true, through), host_mrays(through, 20000, hair_any));
    const auto fur_gather = strand_gather_rays(furball_hair(fur), hair_rays / 128, 8, 16);
    report("furball, gather order (x16)", fur_gather, trace(ctx, hair_gpu, true, fur_gather),
           host_mrays(fur_gather, 20000, hair_any));
    return 0;
}

} // namespace
} // namespace fg::bench

int main(int argc, char** argv) {
    try {
        return fg::bench::run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "furgather_bench_bvh: %s\n", e.what());
        return 1;
    }
}
