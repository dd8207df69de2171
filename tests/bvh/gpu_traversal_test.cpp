// The GLSL traversals (shaders/lib/bvh_skin.glsl, bvh_hair.glsl) under lavapipe against the C++
// brute force, on the real skins and a generated groom, on random and adversarial rays, at
// several scales and offsets; and rays leaving the skin from its surface never hit their own
// triangle.
//
// Agreement: hit/miss identical and t within 1e-6 relative, except for rays in the numerically
// ambiguous class of ambiguity.h, which are counted and printed. Why 1e-6: both sides run the
// same float operations in the same order (GLSL `precise`, no FMA contraction), so t can only
// differ by the Vulkan-allowed error of division (2.5 ulp) and square root (3 ulp, hair),
// about 4e-7 relative; 1e-6 leaves room for one more rounding.
#include "bvh/ambiguity.h"
#include "bvh/bvh_test_scenes.h"
#include "bvh/gpu_queries.h"

#include "bvh/brute_force.h"
#include "bvh/gpu_bvh.h"
#include "bvh/ray_offset.h"
#include "bvh/segment_bvh.h"
#include "bvh/traverse.h"
#include "bvh/triangle_bvh.h"
#include "gpu.h"

#include <bit>
#include <cstdio>
#include <string>

namespace fg::test {
namespace {

#ifdef NDEBUG
constexpr std::size_t kRayScale = 4; // optimized brute force: more rays in the same time
#else
constexpr std::size_t kRayScale = 1;
#endif

constexpr float kTRelTolerance = 1e-6f;

struct Tally {
    std::size_t rays = 0, hits = 0, ambiguous = 0, unexplained = 0;
    std::string first;
    void fail(std::size_t i, const std::string& what) {
        if (unexplained++ == 0) first = "ray " + std::to_string(i) + ": " + what;
    }
};

std::string describe(const Tally& t) {
    return std::to_string(t.rays) + " rays, " + std::to_string(t.hits) + " hits, " +
           std::to_string(t.ambiguous) + " ambiguous disagreements, " + std::to_string(t.unexplained) +
           " unexplained" + (t.first.empty() ? "" : " (first: " + t.first + ")");
}

bool t_agrees(float a, float b) { return std::abs(a - b) <= kTRelTolerance * std::max(a, b); }

void compare_skin(const scene::Mesh& mesh, const bvh::Ray& ray, const gpu::BvhTestSkinResult& g,
                  std::size_t i, Tally& tally) {
    ++tally.rays;
    const bvh::TriangleHit c = bvh::brute_closest_hit(mesh, ray);
    const bool c_any = c.hit(); // brute_any_hit by definition: same routine, same interval
    const bool g_hit = g.closest.triangle != gpu::kBvhNoHit;
    tally.hits += c.hit();
    bool ambiguous = false;
    const auto explain = [&](uint32_t tri, const char* what) {
        if (tri != gpu::kBvhNoHit && ambiguous_for_triangle(mesh, tri, ray)) {
            ambiguous = true;
        } else {
            tally.fail(i, std::string(what) + " cpu tri " + std::to_string(c.triangle) + " t " + std::to_string(c.t) +
                              ", gpu tri " + std::to_string(g.closest.triangle) + " t " + std::to_string(g.closest.t));
        }
    };
    if (c.hit() != g_hit) {
        explain(c.hit() ? c.triangle : g.closest.triangle, "closest hit/miss");
    } else if (c.hit() && !t_agrees(c.t, g.closest.t)) {
        explain(c.t < g.closest.t ? c.triangle : g.closest.triangle, "closest t");
    }
    if (c_any != (g.any != 0)) {
        if (c_any) {
            bool all = true;
            for (uint32_t tri : all_triangle_hits(mesh, ray)) all = all && ambiguous_for_triangle(mesh, tri, ray);
            if (all) ambiguous = true; else tally.fail(i, "any hit: gpu misses what cpu hits");
        } else {
            explain(g.closest.triangle, "any hit: gpu hits what cpu misses");
        }
    }
    tally.ambiguous += ambiguous;
}

void compare_hair(const scene::Groom& groom, const bvh::Ray& ray, uint32_t ignore, const gpu::BvhTestHairResult& g,
                  std::size_t i, Tally& tally) {
    ++tally.rays;
    const bvh::SegmentHit c = bvh::brute_closest_hit(groom, ray, ignore);
    const bool c_any = c.hit(); // brute_any_hit by definition
    const bool g_hit = g.closest.segment != gpu::kBvhNoHit;
    tally.hits += c.hit();
    bool ambiguous = false;
    const auto explain = [&](uint32_t seg, const char* what) {
        if (seg != gpu::kBvhNoHit && ambiguous_for_segment(groom, seg, ray)) {
            ambiguous = true;
        } else {
            tally.fail(i, std::string(what) + " cpu seg " + std::to_string(c.segment) + " t " + std::to_string(c.t) +
                              ", gpu seg " + std::to_string(g.closest.segment) + " t " + std::to_string(g.closest.t));
        }
    };
    if (c.hit() != g_hit) {
        explain(c.hit() ? c.segment : g.closest.segment, "closest hit/miss");
    } else if (c.hit()) {
        if (!t_agrees(c.t, g.closest.t)) explain(c.t < g.closest.t ? c.segment : g.closest.segment, "closest t");
        else if (c.segment == g.closest.segment && (c.strand != g.closest.strand || std::abs(c.s - g.closest.s) > 1e-4f))
            tally.fail(i, "strand or s of the same segment differ");
    }
    if (c_any != (g.any != 0)) {
        if (c_any) {
            bool all = true;
            for (uint32_t seg : all_segment_hits(groom, ray, ignore)) all = all && ambiguous_for_segment(groom, seg, ray);
            if (all) ambiguous = true; else tally.fail(i, "any hit: gpu misses what cpu hits");
        } else {
            explain(g.closest.segment, "any hit: gpu hits what cpu misses");
        }
    }
    tally.ambiguous += ambiguous;
}

glm::vec3 lower(const std::vector<glm::vec3>& p) {
    glm::vec3 lo(std::numeric_limits<float>::infinity());
    for (const glm::vec3& v : p) lo = glm::min(lo, v);
    return lo;
}
glm::vec3 upper(const std::vector<glm::vec3>& p) {
    glm::vec3 hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& v : p) hi = glm::max(hi, v);
    return hi;
}

Tally check_skin(vk::Context& ctx, const scene::Mesh& mesh, std::size_t random, std::size_t per_kind, uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<bvh::Ray> rays = random_rays(lower(mesh.positions), upper(mesh.positions), random, rng);
    const std::vector<bvh::Ray> hard = adversarial_skin_rays(mesh, per_kind, rng);
    rays.insert(rays.end(), hard.begin(), hard.end());
    std::vector<gpu::BvhTestRay> test_rays;
    for (const bvh::Ray& r : rays) test_rays.push_back(to_test_ray(r));
    const bvh::Bvh bvh = bvh::build_triangle_bvh(mesh);
    const bvh::GpuBvh gpu_bvh = bvh::upload_skin_bvh(ctx, bvh, mesh, "test skin");
    const auto results = run_skin_queries(ctx, gpu_bvh, test_rays);
    Tally tally;
    for (std::size_t i = 0; i < rays.size(); ++i) compare_skin(mesh, rays[i], results[i], i, tally);
    return tally;
}

class GpuSkinTraversal : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(GpuSkinTraversal, MatchesBruteForceOnRandomAndAdversarialRays) {
    const scene::Mesh& mesh = shared_mesh(GetParam());
    // Brute force costs rays x triangles: fewer rays for the bigger meshes.
    const std::size_t budget = kRayScale * 20'000'000 / mesh.triangles.size();
    const Tally t = check_skin(ctx(), mesh, budget / 2, budget / 10, 11);
    std::printf("%s: %s\n", GetParam(), describe(t).c_str());
    EXPECT_EQ(t.unexplained, 0u) << describe(t);
    EXPECT_GT(t.hits, t.rays / 10) << "the rays should mostly test something";
}

INSTANTIATE_TEST_SUITE_P(Skins, GpuSkinTraversal,
                         ::testing::Values("bear/bear.obj", "ratboy/ratboy_body.obj", "sintel/sintel.obj"),
                         [](const auto& param_info) { return std::string(param_info.param).substr(0, std::string(param_info.param).find('/')); });

class GpuSkinScale : public GpuTest {};

TEST_F(GpuSkinScale, AgreesAtTinyAndHugeScalesAndFarFromTheOrigin) {
    const scene::Mesh& base = shared_mesh("sintel/sintel.obj");
    struct Case { float scale; float offset; };
    for (const Case c : {Case{1e-3f, 0.0f}, Case{1e4f, 0.0f}, Case{1.0f, 1e5f}, Case{1e-3f, 1e5f * 1e-3f}}) {
        const scene::Mesh mesh = transformed(base, c.scale, glm::vec3(c.offset, -0.5f * c.offset, 0.25f * c.offset));
        const Tally t = check_skin(ctx(), mesh, kRayScale * 500, kRayScale * 100, 12);
        std::printf("scale %g offset %g: %s\n", c.scale, c.offset, describe(t).c_str());
        EXPECT_EQ(t.unexplained, 0u) << "scale " << c.scale << " offset " << c.offset << ": " << describe(t);
    }
}

TEST_F(GpuSkinScale, RaysAtSharedEdgesNeverLeakThrough) {
    // Watertightness: a ray aimed from outside at the midpoint of an edge shared by two
    // triangles, both of which face it the same way (so they lie on either side of the edge in
    // its view), must hit the skin at that point: t = 1, its direction being the offset to the
    // midpoint. tmax 1.001: the rounded midpoint lies an ulp off the edge, which a grazing ray
    // turns into a hit up to 3e-5 later (measured); a ray through a crack would go on to the far
    // side of the body, hundreds of times further. At every scale. At a fold seen edge-on
    // (triangles facing opposite ways) a ray may rightly pass, so those are not counted.
    for (const char* file : {"bear/bear.obj", "ratboy/ratboy_body.obj", "sintel/sintel.obj"}) {
        const std::vector<glm::uvec4> edges = interior_edges(shared_mesh(file));
        ASSERT_GT(edges.size(), 1000u) << file;
        for (const float scale : {1e-3f, 1.0f, 1e4f}) {
            const scene::Mesh mesh = transformed(shared_mesh(file), scale, glm::vec3(0.0f));
            std::mt19937 rng(5);
            const glm::vec3 lo = lower(mesh.positions), hi = upper(mesh.positions);
            std::uniform_real_distribution<float> u(0.0f, 1.0f);
            std::vector<gpu::BvhTestRay> rays;
            while (rays.size() < 2000) {
                const glm::uvec4 e = edges[rng() % edges.size()];
                const glm::vec3 a = mesh.positions[e.x], b = mesh.positions[e.y];
                const glm::vec3 m = 0.5f * (a + b);
                const glm::vec3 o = lo - (hi - lo) + 3.0f * (hi - lo) * glm::vec3(u(rng), u(rng), u(rng));
                const glm::vec3 n1 = glm::cross(b - a, mesh.positions[e.z] - a);
                const glm::vec3 n2 = glm::cross(a - b, mesh.positions[e.w] - b);
                if ((glm::dot(n1, m - o) > 0.0f) != (glm::dot(n2, m - o) > 0.0f)) continue;
                rays.push_back(to_test_ray({o, m - o, 1.001f}));
            }
            const bvh::GpuBvh g = bvh::upload_skin_bvh(ctx(), bvh::build_triangle_bvh(mesh), mesh, "edges");
            const auto results = run_skin_queries(ctx(), g, rays);
            std::size_t leaks = 0;
            for (const auto& r : results) leaks += r.closest.triangle == gpu::kBvhNoHit || r.any == 0;
            EXPECT_EQ(leaks, 0u) << file << " at scale " << scale;
        }
    }
}

TEST_F(GpuSkinScale, RaysLeavingTheSkinNeverHitTheirOwnTriangle) {
    // From barycentric points on the skin (rounded as a renderer's hit points are) into the
    // outward hemisphere, a quarter of them grazing. With offset_ray_origin (GLSL) no ray may
    // hit its own triangle at any scale; without it some do, so the test can fail.
    std::size_t self_hits_without_offset = 0;
    for (const char* file : {"bear/bear.obj", "ratboy/ratboy_body.obj", "sintel/sintel.obj"}) {
        struct Case { float scale; float offset; };
        for (const Case c : {Case{1.0f, 0.0f}, Case{1e-3f, 0.0f}, Case{1e4f, 0.0f}, Case{1.0f, 1e5f}}) {
            const scene::Mesh mesh = transformed(shared_mesh(file), c.scale, glm::vec3(c.offset, 0.0f, -c.offset));
            std::mt19937 rng(9);
            const std::vector<SurfaceSample> samples = surface_samples(mesh, 2000, rng);
            std::vector<gpu::BvhTestRay> rays;
            for (const SurfaceSample& s : samples) {
                gpu::BvhTestRay r{s.point, std::numeric_limits<float>::infinity(), s.dir, 0u, s.normal, gpu::kBvhNoHit};
                rays.push_back(r);
                r.flags = gpu::kBvhTestOffsetOrigin;
                rays.push_back(r);
            }
            const bvh::GpuBvh g = bvh::upload_skin_bvh(ctx(), bvh::build_triangle_bvh(mesh), mesh, "self");
            const auto results = run_skin_queries(ctx(), g, rays);
            std::size_t self_hits = 0, twin_mismatch = 0;
            for (std::size_t i = 0; i < samples.size(); ++i) {
                self_hits_without_offset += results[2 * i].closest.triangle == samples[i].triangle;
                const auto& r = results[2 * i + 1];
                self_hits += r.closest.triangle == samples[i].triangle;
                const glm::vec3 host = bvh::offset_ray_origin(samples[i].point, samples[i].normal);
                twin_mismatch += std::bit_cast<glm::uvec3>(host) != std::bit_cast<glm::uvec3>(r.origin);
            }
            EXPECT_EQ(self_hits, 0u) << file << " scale " << c.scale << " offset " << c.offset;
            EXPECT_EQ(twin_mismatch, 0u) << "GLSL and C++ offset_ray_origin differ";
        }
    }
    EXPECT_GT(self_hits_without_offset, 0u) << "the unoffset rays should show the problem the offset solves";
}

// --- hair ---

Tally check_hair(vk::Context& ctx, const scene::Groom& groom, std::size_t random, std::size_t per_kind, uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<bvh::Ray> rays = random_rays(lower(groom.points), upper(groom.points), random, rng);
    const std::vector<bvh::Ray> hard = adversarial_hair_rays(groom, per_kind, rng);
    rays.insert(rays.end(), hard.begin(), hard.end());
    // Every other ray ignores a strand: the nearest one it would hit, so that matters.
    std::vector<uint32_t> ignore(rays.size(), gpu::kBvhNoHit);
    std::vector<gpu::BvhTestRay> test_rays;
    const bvh::Bvh bvh = bvh::build_segment_bvh(groom);
    const std::vector<uint32_t> strand_of = bvh::strand_of_points(groom);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        if (i % 2) ignore[i] = bvh::closest_hit(bvh, groom, strand_of, rays[i]).strand;
        test_rays.push_back(to_test_ray(rays[i], ignore[i]));
    }
    const bvh::GpuBvh gpu_bvh = bvh::upload_hair_bvh(ctx, bvh, groom, "test hair");
    const auto results = run_hair_queries(ctx, gpu_bvh, test_rays);
    Tally tally;
    for (std::size_t i = 0; i < rays.size(); ++i) compare_hair(groom, rays[i], ignore[i], results[i], i, tally);
    return tally;
}

class GpuHairTraversal : public GpuTest {};

TEST_F(GpuHairTraversal, MatchesBruteForceOnAGeneratedGroom) {
    // 800 strands x 6 segments on a unit sphere: fur 0.3 long, radius 0.01 to 0.002.
    const scene::Groom groom = sphere_groom(800, 6, 0.3f, 0.01f, 0.002f, 3);
    const Tally t = check_hair(ctx(), groom, kRayScale * 800, kRayScale * 160, 21);
    std::printf("groom: %s\n", describe(t).c_str());
    EXPECT_EQ(t.unexplained, 0u) << describe(t);
    EXPECT_GT(t.hits, t.rays / 10);
}

TEST_F(GpuHairTraversal, AgreesAtTinyAndHugeScalesAndFarFromTheOrigin) {
    // Far from the origin only at a scale where float can still place a strand: hair 0.002
    // thick at 1e5 would be below the ulp of its own coordinates (0.008).
    const scene::Groom base = sphere_groom(400, 6, 0.3f, 0.01f, 0.002f, 4);
    struct Case { float scale; float offset; };
    for (const Case c : {Case{1e-3f, 0.0f}, Case{1e4f, 0.0f}, Case{1e3f, 1e5f}}) {
        const scene::Groom groom = transformed(base, c.scale, glm::vec3(c.offset, c.offset, -c.offset));
        const Tally t = check_hair(ctx(), groom, kRayScale * 400, kRayScale * 80, 22);
        std::printf("hair scale %g offset %g: %s\n", c.scale, c.offset, describe(t).c_str());
        EXPECT_EQ(t.unexplained, 0u) << "scale " << c.scale << ": " << describe(t);
    }
}

TEST_F(GpuHairTraversal, RaysLeavingAStrandIgnoreItOnlyWhenAsked) {
    // From a point just outside a strand (three radii off its axis), aimed at its axis: the
    // strand is hit unless its id is ignored (except where another strand comes first, as the
    // brute force tells); past it, other strands are still found.
    const scene::Groom groom = sphere_groom(400, 8, 0.3f, 0.01f, 0.002f, 5);
    std::mt19937 rng(6);
    std::vector<gpu::BvhTestRay> rays;
    std::vector<uint32_t> strands;
    for (int i = 0; i < 2000; ++i) {
        const uint32_t s = static_cast<uint32_t>(rng() % groom.strand_count());
        const uint32_t p = groom.strand_offsets[s] + 1;
        const glm::vec3 mid = 0.5f * (groom.points[p] + groom.points[p + 1]);
        const glm::vec3 axis = glm::normalize(groom.points[p + 1] - groom.points[p]);
        glm::vec3 off = random_direction(rng);
        off = glm::normalize(off - glm::dot(off, axis) * axis);
        const float r = 0.5f * (groom.radii[p] + groom.radii[p + 1]);
        const bvh::Ray ray{mid + 3.0f * r * off, -off};
        rays.push_back(to_test_ray(ray));
        rays.push_back(to_test_ray(ray, s));
        strands.push_back(s);
    }
    const bvh::GpuBvh g = bvh::upload_hair_bvh(ctx(), bvh::build_segment_bvh(groom), groom, "own strand");
    const auto results = run_hair_queries(ctx(), g, rays);
    std::size_t own_without = 0, own_expected = 0, own_with = 0, others_with = 0;
    for (std::size_t i = 0; i < strands.size(); ++i) {
        own_without += results[2 * i].closest.strand == strands[i];
        const bvh::Ray r{rays[2 * i].origin, rays[2 * i].dir, rays[2 * i].tmax};
        own_expected += bvh::brute_closest_hit(groom, r).strand == strands[i];
        own_with += results[2 * i + 1].closest.strand == strands[i];
        others_with += results[2 * i + 1].closest.segment != gpu::kBvhNoHit;
    }
    EXPECT_EQ(own_without, own_expected);
    EXPECT_GT(own_expected, strands.size() * 9 / 10) << "aimed at its axis, the strand is nearly always first";
    EXPECT_EQ(own_with, 0u);
    EXPECT_GT(others_with, 0u);
}

TEST_F(GpuHairTraversal, RaysFromInsideAStrandSeeOut) {
    // From a point on a strand's axis (inside its round cone and, where strands cross, inside
    // others'), with no strand ignored: the cones holding the origin never count (only entries
    // do, ray_round_cone.h); the GPU agrees with the brute force ray by ray, and the rays that
    // are blocked are blocked by what lies outside (the brute force's closest hit from outside).
    const scene::Groom groom = sphere_groom(400, 8, 0.3f, 0.01f, 0.002f, 5);
    std::mt19937 rng(7);
    std::vector<gpu::BvhTestRay> rays;
    std::vector<uint32_t> strands;
    for (int i = 0; i < 4000; ++i) {
        const uint32_t s = static_cast<uint32_t>(rng() % groom.strand_count());
        const uint32_t p = groom.strand_offsets[s] + 1;
        rays.push_back(to_test_ray(bvh::Ray{0.5f * (groom.points[p] + groom.points[p + 1]), random_direction(rng)}));
        strands.push_back(s);
    }
    const bvh::GpuBvh g = bvh::upload_hair_bvh(ctx(), bvh::build_segment_bvh(groom), groom, "from inside");
    const auto results = run_hair_queries(ctx(), g, rays);
    std::size_t own_segment = 0, disagree = 0, ambiguous = 0, blocked = 0;
    for (std::size_t i = 0; i < strands.size(); ++i) {
        const bvh::Ray r{rays[i].origin, rays[i].dir, rays[i].tmax};
        const bvh::SegmentHit c = bvh::brute_closest_hit(groom, r);
        const uint32_t seg = groom.strand_offsets[strands[i]] + 1;
        own_segment += results[i].closest.segment == seg;
        blocked += results[i].any != 0;
        if ((c.hit() != (results[i].any != 0)) || c.segment != results[i].closest.segment) {
            // Numerically ambiguous rays (ambiguity.h) may differ; any other difference fails.
            const uint32_t a = c.hit() ? c.segment : results[i].closest.segment;
            if (ambiguous_for_segment(groom, a, r)) ++ambiguous; else ++disagree;
        }
    }
    EXPECT_EQ(own_segment, 0u) << "the segment holding the origin blocked a ray from inside";
    EXPECT_EQ(disagree, 0u);
    EXPECT_LT(blocked, strands.size() / 2) << "most rays leave a sparse groom";
    std::printf("from inside: %zu of %zu rays blocked (by other segments), %zu ambiguous\n", blocked,
                strands.size(), ambiguous);
}

} // namespace
} // namespace fg::test
