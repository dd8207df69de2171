// furgather_bench_embree: the rays of furgather_bench_bvh (bench_scenes.h) traced by Embree 3
// on the CPU, as the bar the lavapipe traversal is measured against: triangles for the bear's
// skin, round linear curves (the same round cones) for the furball, rtcOccluded1M over chunks
// of rays on --threads std::threads. Built only where CMake finds Debian's libembree-dev.
#include "bench/bench_scenes.h"

#include "scene/obj_reader.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace fg::bench {
namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

RTCScene skin_scene(RTCDevice device, const scene::Mesh& mesh) {
    RTCScene scene = rtcNewScene(device);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) std::memcpy(v + 3 * i, &mesh.positions[i], 12);
    auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(uint32_t), mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) std::memcpy(idx + 3 * i, &mesh.triangles[i], 12);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    return scene;
}

// Hair rays skip their own strand's segments, as hair_any_hit does: an occlusion filter that
// rejects a hit on BenchRay::ignore_strand. `rays` is the batch being traced (RTCRay::id
// indexes it).
struct OwnStrandFilter {
    std::vector<uint32_t> segment_strand; // per curve primitive
    const std::vector<BenchRay>* rays = nullptr;
};

void skip_own_strand(const RTCFilterFunctionNArguments* args) {
    const auto* f = static_cast<const OwnStrandFilter*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        const unsigned id = RTCRayN_id(args->ray, args->N, i);
        if (f->segment_strand[prim] == (*f->rays)[id].ignore_strand) args->valid[i] = 0;
    }
}

// With a filter, hits on a ray's own strand are skipped (at the cost of a call per hit found).
RTCScene hair_scene(RTCDevice device, const scene::Groom& groom, OwnStrandFilter* filter) {
    RTCScene scene = rtcNewScene(device);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                          4 * sizeof(float), groom.points.size()));
    for (std::size_t i = 0; i < groom.points.size(); ++i) {
        std::memcpy(v + 4 * i, &groom.points[i], 12);
        v[4 * i + 3] = groom.radii[i];
    }
    std::vector<uint32_t> segs;
    for (std::size_t s = 0; s < groom.strand_count(); ++s)
        for (uint32_t i = groom.strand_offsets[s]; i + 1 < groom.strand_offsets[s + 1]; ++i) {
            segs.push_back(i);
            if (filter) filter->segment_strand.push_back(static_cast<uint32_t>(s));
        }
    auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT,
                                                               sizeof(uint32_t), segs.size()));
    std::memcpy(idx, segs.data(), segs.size() * sizeof(uint32_t));
    if (filter) {
        rtcSetGeometryUserData(g, filter);
        rtcSetGeometryOccludedFilterFunction(g, skip_own_strand);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    return scene;
}

double commit_ms(RTCScene scene) {
    const double t0 = now();
    rtcCommitScene(scene);
    return (now() - t0) * 1e3;
}

// Occlusion rays in chunks handed out by an atomic counter (so uneven chunks balance).
double trace(RTCScene scene, const std::vector<BenchRay>& in, unsigned threads, std::size_t& occluded) {
    std::vector<RTCRay> rays(in.size());
    const auto reset = [&] {
        for (std::size_t i = 0; i < in.size(); ++i) {
            RTCRay& r = rays[i];
            r.org_x = in[i].origin.x;
            r.org_y = in[i].origin.y;
            r.org_z = in[i].origin.z;
            r.tnear = 0.0f;
            r.dir_x = in[i].dir.x;
            r.dir_y = in[i].dir.y;
            r.dir_z = in[i].dir.z;
            r.time = 0.0f;
            r.tfar = in[i].tmax;
            r.mask = 0xffffffffu;
            r.id = static_cast<unsigned>(i);
            r.flags = 0;
        }
    };
    constexpr std::size_t kChunk = 1024;
    std::vector<double> times;
    for (int run = 0; run < 4; ++run) {
        reset();
        std::atomic<std::size_t> next{0};
        const auto work = [&] {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            for (std::size_t c = next.fetch_add(kChunk); c < rays.size(); c = next.fetch_add(kChunk))
                rtcOccluded1M(scene, &context, &rays[c], static_cast<unsigned>(std::min(kChunk, rays.size() - c)),
                              sizeof(RTCRay));
        };
        const double t0 = now();
        std::vector<std::thread> pool;
        for (unsigned i = 1; i < threads; ++i) pool.emplace_back(work);
        work();
        for (auto& t : pool) t.join();
        if (run > 0) times.push_back(now() - t0);
    }
    std::sort(times.begin(), times.end());
    occluded = 0;
    for (const RTCRay& r : rays) occluded += r.tfar == -std::numeric_limits<float>::infinity();
    return static_cast<double>(in.size()) / times[times.size() / 2] * 1e-6;
}

void report(const char* what, RTCScene scene, const std::vector<BenchRay>& rays, unsigned threads,
            OwnStrandFilter* filter = nullptr) {
    if (filter) filter->rays = &rays;
    std::size_t occluded = 0;
    const double mrays = trace(scene, rays, threads, occluded);
    std::printf("  %-28s %8zu rays  %6.2f%% occluded  %7.3f Mrays/s\n", what, rays.size(),
                100.0 * static_cast<double>(occluded) / static_cast<double>(rays.size()), mrays);
}

int run(int argc, char** argv) {
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    uint32_t skin_rays = 1u << 20, hair_rays = 1u << 18;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = static_cast<unsigned>(std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--skin-rays") && i + 1 < argc) skin_rays = static_cast<uint32_t>(std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--hair-rays") && i + 1 < argc) hair_rays = static_cast<uint32_t>(std::atoi(argv[++i]));
        else {
            std::fprintf(stderr, "usage: furgather_bench_embree [--threads N] [--skin-rays N] [--hair-rays N]\n");
            return 2;
        }
    }
    const std::string config = "threads=" + std::to_string(threads);
    RTCDevice device = rtcNewDevice(config.c_str());
    if (!device) throw std::runtime_error("rtcNewDevice failed");
    std::printf("furgather_bench_embree: Embree %d.%d.%d, %u threads\n", RTC_VERSION_MAJOR, RTC_VERSION_MINOR,
                RTC_VERSION_PATCH, threads);
    const scene::Mesh bear = scene::load_obj(bear_path());
    RTCScene skin = skin_scene(device, bear);
    std::printf("  build skin:  %8.1f ms\n", commit_ms(skin));
    const scene::Groom fur = furball();
    RTCScene hair = hair_scene(device, fur, nullptr);
    std::printf("  build hair:  %8.1f ms\n", commit_ms(hair));
    OwnStrandFilter filter;
    RTCScene own_strand_hair = hair_scene(device, fur, &filter);
    commit_ms(own_strand_hair);
    std::printf("occlusion rays (rtcOccluded1M):\n");
    report("bear, from the skin (x16)", skin, skin_surface_rays(bear, skin_rays / 16, 16), threads);
    report("bear, gather order (x16)", skin, strand_gather_rays(bear_hair(bear), skin_rays / 128, 8, 16), threads);
    report("bear, random", skin, random_rays(bear, skin_rays), threads);
    report("furball, through the fur", hair, furball_rays(hair_rays), threads);
    report("furball, gather order (x16)", own_strand_hair,
           strand_gather_rays(furball_hair(fur), hair_rays / 128, 8, 16), threads, &filter);
    rtcReleaseScene(skin);
    rtcReleaseScene(hair);
    rtcReleaseScene(own_strand_hair);
    rtcReleaseDevice(device);
    return 0;
}

} // namespace
} // namespace fg::bench

int main(int argc, char** argv) {
    try {
        return fg::bench::run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "furgather_bench_embree: %s\n", e.what());
        return 1;
    }
}
