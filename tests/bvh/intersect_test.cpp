// The primitive tests on known cases: the watertight triangle test, the round cone, the ray
// origin offset and the closest point on a triangle.
#include "bvh/closest_point_triangle.h"
#include "bvh/ray_offset.h"
#include "bvh/ray_round_cone.h"
#include "bvh/ray_triangle.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>

namespace fg::test {
namespace {

bool tri_hit(glm::vec3 o, glm::vec3 d, float tmax, glm::vec3 a, glm::vec3 b, glm::vec3 c, float& t, glm::vec2& bary) {
    return bvh::intersect_triangle(bvh::watertight_setup(o, d), tmax, a, b, c, t, bary);
}

TEST(RayTriangle, HitsWithBarycentricsAndRespectsTheOpenInterval) {
    const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    float t;
    glm::vec2 bary;
    ASSERT_TRUE(tri_hit({0.25f, 0.5f, 2}, {0, 0, -1}, 10, a, b, c, t, bary));
    EXPECT_EQ(t, 2.0f);
    EXPECT_EQ(bary, glm::vec2(0.25f, 0.5f));
    ASSERT_TRUE(tri_hit({0.25f, 0.5f, -2}, {0, 0, 2}, 10, a, b, c, t, bary)) << "two-sided";
    EXPECT_EQ(t, 1.0f);
    EXPECT_FALSE(tri_hit({0.25f, 0.5f, 2}, {0, 0, -1}, 2.0f, a, b, c, t, bary)) << "t == tmax is outside";
    EXPECT_FALSE(tri_hit({0.25f, 0.5f, 0}, {0, 0, -1}, 10, a, b, c, t, bary)) << "t == 0 is outside";
    EXPECT_FALSE(tri_hit({0.25f, 0.5f, 2}, {0, 0, 1}, 10, a, b, c, t, bary)) << "behind";
    EXPECT_FALSE(tri_hit({0.8f, 0.8f, 2}, {0, 0, -1}, 10, a, b, c, t, bary));
    EXPECT_FALSE(tri_hit({-1, 0.5f, 0}, {1, 0, 0}, 10, a, b, c, t, bary)) << "in the plane";
}

TEST(RayTriangle, SharedEdgesHaveNoCracks) {
    // Two triangles sharing a skewed edge; rays aimed at points of the shared edge from random
    // origins must hit one of them (the point is rounded, so it lies within an ulp of the edge).
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int misses = 0;
    for (int i = 0; i < 20000; ++i) {
        const glm::vec3 p(u(rng) * 100, u(rng) * 100, u(rng) * 100), q = p + glm::vec3(u(rng), u(rng), u(rng));
        const glm::vec3 l = p + glm::vec3(u(rng), u(rng), u(rng)), r = p + glm::vec3(u(rng), u(rng), u(rng));
        // Triangles (p, q, l) and (q, p, r): consistent winding across the edge p-q.
        const float f = 0.5f + 0.4f * u(rng);
        const glm::vec3 target = p + f * (q - p);
        const glm::vec3 o = target + 10.0f * glm::vec3(u(rng), u(rng), u(rng));
        float t;
        glm::vec2 bary;
        const bool h1 = tri_hit(o, target - o, 2, p, q, l, t, bary);
        const bool h2 = tri_hit(o, target - o, 2, q, p, r, t, bary);
        // Only rays that see both triangles from the same side: then the two lie on opposite
        // sides of the edge in the ray's view and the exact ray hits one of them; at a fold
        // seen edge-on it may pass by.
        const glm::vec3 n1 = glm::cross(q - p, l - p), n2 = glm::cross(p - q, r - q);
        if ((glm::dot(n1, target - o) > 0.0f) != (glm::dot(n2, target - o) > 0.0f)) continue;
        misses += !h1 && !h2;
    }
    EXPECT_EQ(misses, 0);
}

TEST(RoundCone, CylinderSidesCapsAndTaper) {
    float t, s;
    const glm::vec4 p0(0, 0, 0, 0.5f), p1(0, 0, 4, 0.5f);
    ASSERT_TRUE(bvh::intersect_round_cone(glm::vec3(5, 0, 1), glm::vec3(-1, 0, 0), 100.0f, p0, p1, t, s));
    EXPECT_NEAR(t, 4.5f, 1e-5f);
    EXPECT_NEAR(s, 0.25f, 1e-5f);
    // Along the axis: the p0 cap sphere first, 0.5 before p0.
    ASSERT_TRUE(bvh::intersect_round_cone(glm::vec3(0, 0, -3), glm::vec3(0, 0, 2), 100.0f, p0, p1, t, s));
    EXPECT_NEAR(t, 1.25f, 1e-6f);
    EXPECT_EQ(s, 0.0f);
    // Just past the cap's rim misses; tmax before the surface misses.
    EXPECT_FALSE(bvh::intersect_round_cone(glm::vec3(0.51f, 0, -3), glm::vec3(0, 0, 1), 100.0f, p0, p1, t, s));
    EXPECT_FALSE(bvh::intersect_round_cone(glm::vec3(5, 0, 1), glm::vec3(-1, 0, 0), 4.4f, p0, p1, t, s));
    // From inside: only entries count, the exit is no hit (round_cone_inside_test below).
    EXPECT_FALSE(bvh::intersect_round_cone(glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), 100.0f, p0, p1, t, s));
    // Tapered: radius 1 at z=0 to 0 at z=10 (tip), ray across at z=5 hits the lateral cone at
    // the distance to the tangent cone: its half-angle a has sin a = 1/10, the surface line at
    // height z lies (1 - z sin a)/cos a from the axis.
    const glm::vec4 q0(0, 0, 0, 1.0f), q1(0, 0, 10, 0.0f);
    ASSERT_TRUE(bvh::intersect_round_cone(glm::vec3(5, 0, 5), glm::vec3(-1, 0, 0), 100.0f, q0, q1, t, s));
    const float sin_a = 0.1f, cos_a = std::sqrt(1 - sin_a * sin_a);
    // The surface point (x, 5) with x cos a + 5 sin a = 1 (the tangent line's equation).
    EXPECT_NEAR(5.0f - t, (1.0f - 5.0f * sin_a) / cos_a, 1e-5f);
    // One sphere inside the other: the bigger sphere.
    ASSERT_TRUE(bvh::intersect_round_cone(glm::vec3(5, 0, 0), glm::vec3(-1, 0, 0), 100.0f, glm::vec4(0, 0, 0, 2),
                                          glm::vec4(0.5f, 0, 0, 0.1f), t, s));
    EXPECT_NEAR(t, 3.0f, 1e-6f);
}

TEST(RoundCone, AnOriginInsideANeighbourSeesOut) {
    // The bear's case: a shading point on one strand's axis, inside a thick neighbour rooted
    // 0.2 away (radius 0.3 at the root, 0.1 at the tip). Every direction out of the neighbour
    // would hit its wall from inside; none may count. The same rays from just outside it, aimed
    // back across it, do hit it (the test cannot pass by never hitting).
    const glm::vec4 n0(0.2f, 0, 0, 0.3f), n1(0.2f, 0, 4, 0.1f);
    std::mt19937 rng(3);
    std::normal_distribution<float> g;
    int inside = 0, outside_hits = 0, rays = 0;
    for (float z : {0.05f, 0.5f, 1.0f, 2.0f}) {
        const glm::vec3 o(0, 0, z);
        ASSERT_TRUE(bvh::round_cone_contains(o, n0, n1)) << "z " << z;
        for (int i = 0; i < 256; ++i) {
            const glm::vec3 d = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
            float t, s;
            ++rays;
            inside += bvh::intersect_round_cone(o, d, 100.0f, n0, n1, t, s);
            // From 10 away along -d (outside: the cone is 4.4 long), through the same axis point.
            const glm::vec3 far = glm::vec3(0.2f, 0, z) - 10.0f * d;
            outside_hits += bvh::intersect_round_cone(far, d, 100.0f, n0, n1, t, s);
        }
    }
    EXPECT_EQ(inside, 0) << "rays from inside the neighbour counted as blocked by it";
    EXPECT_EQ(outside_hits, rays);
    // The contains test against the definition (union of spheres along the axis, sampled).
    std::uniform_real_distribution<float> ux(-0.2f, 0.6f), uy(-0.4f, 0.4f), uz(-0.5f, 4.5f);
    int disagree = 0, in = 0;
    for (int i = 0; i < 20000; ++i) {
        const glm::vec3 p(ux(rng), uy(rng), uz(rng));
        float m = 1e30f;
        for (int k = 0; k <= 4000; ++k) {
            const float a = static_cast<float>(k) / 4000.0f;
            m = std::min(m, glm::length(p - glm::mix(glm::vec3(n0), glm::vec3(n1), a)) - glm::mix(n0.w, n1.w, a));
        }
        if (std::abs(m) < 1e-3f) continue; // on the surface, to the sampling's precision
        in += m < 0;
        disagree += bvh::round_cone_contains(p, n0, n1) != (m < 0);
    }
    EXPECT_EQ(disagree, 0);
    EXPECT_GT(in, 1000);
}

TEST(RoundCone, ThinStrandsFarAwayStillHit) {
    // A strand 1e-4 thick seen from 100 away (the origin's ulp, 8e-6, is well below the radius),
    // aimed at its axis: without the origin shift the quadratic's discriminant would drown in
    // rounding (|o - p|^2 = 1e4 against r^2 = 1e-8).
    float t, s;
    int hits = 0;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        const glm::vec3 p0(u(rng), u(rng), u(rng)), p1 = p0 + glm::vec3(0.1f, 0.02f * u(rng), 0.03f);
        const glm::vec3 target = p0 + 0.5f * (p1 - p0);
        const glm::vec3 o = target + 100.0f * glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        hits += bvh::intersect_round_cone(o, target - o, 2.0f, glm::vec4(p0, 1e-4f), glm::vec4(p1, 1e-4f), t, s);
    }
    EXPECT_EQ(hits, 1000);
}

TEST(RayOffset, MovesByUlpsAlongTheNormalAndByAFixedStepNearZero) {
    const glm::vec3 p(10.0f, -10.0f, 0.001f), n(1.0f, -1.0f, 1.0f);
    const glm::vec3 o = bvh::offset_ray_origin(p, glm::normalize(n));
    const int32_t ulps = static_cast<int32_t>(256.0f * glm::normalize(n).x); // 147
    EXPECT_EQ(std::bit_cast<int32_t>(o.x) - std::bit_cast<int32_t>(p.x), ulps);
    EXPECT_EQ(std::bit_cast<int32_t>(o.y) - std::bit_cast<int32_t>(p.y), ulps) << "away from zero for negative p along -n";
    EXPECT_LT(o.y, p.y);
    EXPECT_FLOAT_EQ(o.z, 0.001f + glm::normalize(n).z / 65536.0f);
    // Scale-free: the relative step is the same at 1e-3 and 1e4.
    const glm::vec3 a = bvh::offset_ray_origin(glm::vec3(1e4f), glm::vec3(0, 0, 1));
    const glm::vec3 b = bvh::offset_ray_origin(glm::vec3(1.0f), glm::vec3(0, 0, 1));
    EXPECT_EQ(std::bit_cast<int32_t>(a.z) - std::bit_cast<int32_t>(1e4f), 256);
    EXPECT_EQ(std::bit_cast<int32_t>(b.z) - std::bit_cast<int32_t>(1.0f), 256);
}

TEST(ClosestPointOnTriangle, RegionsAndBarycentrics) {
    const glm::vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
    glm::vec3 bary;
    EXPECT_EQ(bvh::closest_point_on_triangle({0.5f, 0.5f, 3}, a, b, c, bary), glm::vec3(0.5f, 0.5f, 0));
    EXPECT_EQ(bary, glm::vec3(0.5f, 0.25f, 0.25f));
    EXPECT_EQ(bvh::closest_point_on_triangle({-1, -1, 1}, a, b, c, bary), a);
    EXPECT_EQ(bvh::closest_point_on_triangle({5, -1, 0}, a, b, c, bary), b);
    EXPECT_EQ(bary, glm::vec3(0, 1, 0));
    EXPECT_EQ(bvh::closest_point_on_triangle({1, -3, 0}, a, b, c, bary), glm::vec3(1, 0, 0));
    EXPECT_EQ(bvh::closest_point_on_triangle({2, 2, 0}, a, b, c, bary), glm::vec3(1, 1, 0));
    EXPECT_EQ(bary, glm::vec3(0, 0.5f, 0.5f));
}

} // namespace
} // namespace fg::test
