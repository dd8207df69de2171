// The host traversal (bvh/traverse.h) and closest_point against the brute force: the same
// intersection routines on the same floats. Hit/miss must be identical. The nearest t may
// differ by an ulp or two where several triangles meet at the hit point (a vertex or an edge:
// each computes its own t) and a box's rounded entry distance culls one of them in one order
// and not in the other, hence t within 1e-6 relative (about 8 ulps).
#include "bvh/bvh_test_scenes.h"

#include "bvh/brute_force.h"
#include "bvh/closest_point.h"
#include "bvh/segment_bvh.h"
#include "bvh/traverse.h"
#include "bvh/triangle_bvh.h"

#include <gtest/gtest.h>

namespace fg::test {
namespace {

#ifdef NDEBUG
constexpr std::size_t kRayScale = 4;
#else
constexpr std::size_t kRayScale = 1;
#endif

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

class HostTraversal : public ::testing::TestWithParam<const char*> {};

TEST_P(HostTraversal, SkinQueriesEqualBruteForce) {
    const scene::Mesh& mesh = shared_mesh(GetParam());
    const bvh::Bvh b = bvh::build_triangle_bvh(mesh);
    std::mt19937 rng(1);
    const std::size_t n = kRayScale * 10'000'000 / mesh.triangles.size();
    std::vector<bvh::Ray> rays = random_rays(lower(mesh.positions), upper(mesh.positions), n, rng);
    const auto hard = adversarial_skin_rays(mesh, n / 10, rng);
    rays.insert(rays.end(), hard.begin(), hard.end());
    std::size_t hits = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const bvh::TriangleHit a = bvh::closest_hit(b, mesh, rays[i]), e = bvh::brute_closest_hit(mesh, rays[i]);
        ASSERT_EQ(a.hit(), e.hit()) << "ray " << i;
        if (a.hit()) {
            ASSERT_LE(std::abs(a.t - e.t), 1e-6f * e.t) << "ray " << i;
        }
        if (a.triangle != e.triangle) {
            ASSERT_TRUE(a.hit() && e.hit()) << "ray " << i;
        }
        ASSERT_EQ(bvh::any_hit(b, mesh, rays[i]), bvh::brute_any_hit(mesh, rays[i])) << "ray " << i;
        hits += a.hit();
    }
    EXPECT_GT(hits, rays.size() / 10);
}

TEST_P(HostTraversal, ClosestPointEqualsBruteForce) {
    const scene::Mesh& mesh = shared_mesh(GetParam());
    const bvh::Bvh b = bvh::build_triangle_bvh(mesh);
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const glm::vec3 lo = lower(mesh.positions), hi = upper(mesh.positions);
    const std::size_t n = kRayScale * 5'000'000 / mesh.triangles.size();
    for (std::size_t i = 0; i < n; ++i) {
        // Half near the surface (as strand roots are), half anywhere around the mesh.
        glm::vec3 p = lo - 0.25f * (hi - lo) + 1.5f * (hi - lo) * glm::vec3(u(rng), u(rng), u(rng));
        if (i % 2) {
            const glm::uvec3 t = mesh.triangles[rng() % mesh.triangles.size()];
            p = mesh.positions[t[0]] + 0.01f * glm::length(hi - lo) * random_direction(rng);
        }
        const bvh::SurfacePoint a = bvh::closest_point(b, mesh, p), e = bvh::brute_closest_point(mesh, p);
        // Equal distances. The same triangle gives the same point; a different one is a tie:
        // a shared edge or vertex (the same point up to rounding) or two distinct surfaces
        // equally far (Sintel has such points), so only check that the BVH's point really lies
        // at that distance, within rounding of the coordinates.
        ASSERT_EQ(a.distance, e.distance) << "point " << i;
        if (a.triangle == e.triangle) {
            ASSERT_EQ(a.position, e.position) << "point " << i;
        } else {
            ASSERT_NEAR(glm::length(a.position - p), a.distance,
                        1e-6f * (glm::length(p) + a.distance)) << "point " << i;
        }
        ASSERT_NEAR(a.barycentric.x + a.barycentric.y + a.barycentric.z, 1.0f, 1e-5f);
    }
    scene::Mesh empty;
    EXPECT_EQ(bvh::closest_point(bvh::Bvh{}, empty, glm::vec3(0)).triangle, bvh::kNoHit);
}

INSTANTIATE_TEST_SUITE_P(Skins, HostTraversal,
                         ::testing::Values("bear/bear.obj", "ratboy/ratboy_body.obj", "sintel/sintel.obj"),
                         [](const auto& param_info) { return std::string(param_info.param).substr(0, std::string(param_info.param).find('/')); });

// Plain (one segment per box) and chunked trees (bvh/segment_bvh.h, the calibration's): 6
// segments per strand, so runs of 4 leave a run of 2.
class HairTraversal : public ::testing::TestWithParam<uint32_t> {};

TEST_P(HairTraversal, QueriesEqualBruteForce) {
    const scene::Groom groom = sphere_groom(500, 6, 0.3f, 0.01f, 0.002f, 7);
    const bvh::Bvh b = bvh::build_segment_bvh(groom, bvh::segment_build_options(), GetParam());
    const bvh::Bvh plain = bvh::build_segment_bvh(groom);
    const std::vector<uint32_t> strand_of = bvh::strand_of_points(groom);
    std::mt19937 rng(3);
    std::vector<bvh::Ray> rays = random_rays(lower(groom.points), upper(groom.points), kRayScale * 400, rng);
    const auto hard = adversarial_hair_rays(groom, kRayScale * 80, rng);
    rays.insert(rays.end(), hard.begin(), hard.end());
    std::size_t hits = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const uint32_t ignore = i % 2 ? static_cast<uint32_t>(i % groom.strand_count()) : bvh::kNoHit;
        const bvh::SegmentHit a = bvh::closest_hit(b, groom, strand_of, rays[i], ignore);
        const bvh::SegmentHit e = bvh::brute_closest_hit(groom, rays[i], ignore);
        ASSERT_EQ(a.hit(), e.hit()) << "ray " << i;
        if (a.hit()) {
            ASSERT_LE(std::abs(a.t - e.t), 1e-6f * e.t) << "ray " << i;
            // the same segment tests in another order: the same nearest distance on these rays
            ASSERT_EQ(a.t, bvh::closest_hit(plain, groom, strand_of, rays[i], ignore).t) << "ray " << i;
        }
        ASSERT_EQ(a.strand == ignore && a.hit(), false);
        ASSERT_EQ(bvh::any_hit(b, groom, strand_of, rays[i], ignore), bvh::brute_any_hit(groom, rays[i], ignore));
        hits += a.hit();
    }
    EXPECT_GT(hits, rays.size() / 10);
}

INSTANTIATE_TEST_SUITE_P(SegmentsPerBox, HairTraversal, ::testing::Values(1u, 3u, 4u));

} // namespace
} // namespace fg::test
