// The procedural skins and groom: geometry facts, determinism for a seed, and the statistics
// the parameters promise.
#include "scene/procedural_groom.h"
#include "scene/procedural_skin.h"
#include "scene/stable_math.h"
#include "scene/stable_random.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace fg::test {
namespace {

using scene::GrowParams;
using scene::Mesh;

// FNV-1a over the groom's bytes: equal hashes of two runs mean identical output.
uint64_t hash_groom(const scene::Groom& g) {
    uint64_t h = 1469598103934665603ull;
    auto add = [&](const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    add(g.points.data(), g.points.size() * sizeof(glm::vec3));
    add(g.radii.data(), g.radii.size() * sizeof(float));
    add(g.strand_offsets.data(), g.strand_offsets.size() * sizeof(uint32_t));
    return h;
}

TEST(ProceduralSkin, IcosphereHasTheExpectedCountsOutwardWindingAndExactNormals) {
    for (int level : {0, 1, 3}) {
        const Mesh m = scene::make_sphere({1, 2, 3}, 2.0f, level);
        const std::size_t faces = 20u << (2 * level);
        EXPECT_EQ(m.triangles.size(), faces);
        EXPECT_EQ(m.positions.size(), faces / 2 + 2); // Euler: V = F/2 + 2
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            EXPECT_NEAR(glm::length(m.positions[i] - glm::vec3(1, 2, 3)), 2.0f, 1e-5f);
            EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-6f);
        }
        for (const glm::uvec3 t : m.triangles) {
            const glm::vec3 n = glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
            EXPECT_GT(glm::dot(n, m.normals[t.x]), 0.0f) << "level " << level;
        }
    }
    EXPECT_TRUE(throws_input_error([] { scene::make_sphere({}, 1, 9); }, {"subdivisions"}));
    EXPECT_TRUE(throws_input_error([] { scene::make_sphere({}, -1, 2); }, {"radius"}));
}

TEST(ProceduralSkin, PlaneIsAGridFacingUp) {
    const Mesh m = scene::make_plane({0, 1, 0}, {2, 4}, 3);
    EXPECT_EQ(m.positions.size(), 16u);
    EXPECT_EQ(m.triangles.size(), 18u);
    float area = 0;
    for (const glm::uvec3 t : m.triangles) {
        const glm::vec3 n = glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
        EXPECT_GT(n.y, 0.0f);
        area += 0.5f * glm::length(n);
    }
    EXPECT_NEAR(area, 8.0f, 1e-5f);
    for (const glm::vec3 p : m.positions) EXPECT_EQ(p.y, 1.0f);
    EXPECT_TRUE(throws_input_error([] { scene::make_plane({}, {1, 1}, 0); }, {"subdivisions"}));
}

TEST(StableMath, SinCosMatchLibmClosely) {
    // Tolerance 4e-15: the Taylor terms left out are below 1e-19 on [-pi/4, pi/4]; the rest is
    // the two-part reduction's rounding at |x| up to 1e4.
    for (double x = -1e4; x < 1e4; x += 7.31) {
        const auto sc = scene::stable_sincos(x);
        ASSERT_NEAR(sc.sin, std::sin(x), 4e-15 * std::max(1.0, std::fabs(x) / 1e3)) << x;
        ASSERT_NEAR(sc.cos, std::cos(x), 4e-15 * std::max(1.0, std::fabs(x) / 1e3)) << x;
    }
    EXPECT_EQ(scene::stable_sincos(0.0).sin, 0.0);
    EXPECT_EQ(scene::stable_sincos(0.0).cos, 1.0);
}

TEST(StableRandom, UniformIsInRangeAndRoughlyUniform) {
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const double u = scene::unit_double(scene::hash3(1, static_cast<uint64_t>(i), 2));
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
    }
    // Mean of n uniforms: sd = 1/sqrt(12 n) = 9e-4; 5 sd.
    EXPECT_NEAR(sum / n, 0.5, 4.6e-3);
    EXPECT_NE(scene::strand_seed(1, 2), scene::strand_seed(2, 1));
}

GrowParams furry(uint32_t count) {
    GrowParams p;
    p.seed = 42;
    p.count = count;
    p.length = 0.3f;
    p.length_variation = 0.2f;
    p.points = 8;
    p.curl_radius = 0.02f;
    p.curl_turns = 2;
    p.gravity = 0.5f;
    p.clump_count = 50;
    p.clump_strength = 0.4f;
    return p;
}

TEST(ProceduralGroom, SameSeedSameBytesOtherSeedOtherBytes) {
    const Mesh skin = scene::make_sphere({0, 0, 0}, 1.0f, 3);
    const auto a = scene::grow_groom(skin, furry(3000));
    const auto b = scene::grow_groom(skin, furry(3000));
    EXPECT_EQ(hash_groom(a), hash_groom(b));
    EXPECT_EQ(a.points, b.points);
    GrowParams other = furry(3000);
    other.seed = 43;
    EXPECT_NE(hash_groom(scene::grow_groom(skin, other)), hash_groom(a));
    // A prefix of strands does not depend on how many follow (each strand hashes its index).
    const auto c = scene::grow_groom(skin, furry(100));
    EXPECT_TRUE(std::equal(c.points.begin(), c.points.end(), a.points.begin()));
}

TEST(ProceduralGroom, CountLengthsRootsAndDirectionsAreAsAsked) {
    const Mesh skin = scene::make_sphere({0, 0, 0}, 1.0f, 4);
    GrowParams p;
    p.seed = 7;
    p.count = 20000;
    p.length = 0.5f;
    p.length_variation = 0.3f;
    p.points = 6;
    const auto g = scene::grow_groom(skin, p);
    ASSERT_EQ(g.strand_count(), 20000u);
    EXPECT_EQ(g.dropped_strands, 0u);
    double sum = 0, lo = 1e9, hi = 0;
    for (std::size_t s = 0; s < g.strand_count(); ++s) {
        const uint32_t a = g.strand_offsets[s];
        ASSERT_EQ(g.point_count(s), 6u);
        double len = 0;
        for (uint32_t i = a + 1; i < g.strand_offsets[s + 1]; ++i) len += glm::length(g.points[i] - g.points[i - 1]);
        sum += len, lo = std::min(lo, len), hi = std::max(hi, len);
        // Roots on the icosphere (its flat faces are within 0.3% of the radius at level 4),
        // straight strands along the interpolated normal, i.e. nearly radial.
        const float r = glm::length(g.points[a]);
        ASSERT_GT(r, 0.995f);
        ASSERT_LE(r, 1.00001f);
        const glm::vec3 dir = glm::normalize(g.points[a + 5] - g.points[a]);
        ASSERT_GT(glm::dot(dir, g.points[a] / r), 0.999f);
    }
    // Lengths uniform in 0.5 x [0.7, 1.3]: mean 0.5, sd of the mean 0.5*0.3/sqrt(3)/sqrt(n) =
    // 6e-4; 5 sd = 3e-3. Extremes within the range (float sums: 1e-5).
    EXPECT_NEAR(sum / 20000.0, 0.5, 3e-3);
    EXPECT_GE(lo, 0.35 - 1e-5);
    EXPECT_LE(hi, 0.65 + 1e-5);
    EXPECT_LT(lo, 0.36);
    EXPECT_GT(hi, 0.64);
}

TEST(ProceduralGroom, RootsAreAreaWeighted) {
    // A 2 x 1 plane: the half with x > 0 has half the area, so about half the roots.
    const Mesh skin = scene::make_plane({0, 0, 0}, {2, 1}, 8);
    GrowParams p;
    p.count = 10000;
    p.length = 0.1f;
    const auto g = scene::grow_groom(skin, p);
    int right = 0;
    for (std::size_t s = 0; s < g.strand_count(); ++s) right += g.points[g.strand_offsets[s]].x > 0;
    // Binomial(10000, 1/2): sd 50; 5 sd.
    EXPECT_NEAR(right, 5000, 250);
}

TEST(ProceduralGroom, DensityGivesCountFromArea) {
    const Mesh skin = scene::make_plane({0, 0, 0}, {2, 3}, 2);
    GrowParams p;
    p.density = 100.0;
    p.length = 0.1f;
    EXPECT_EQ(scene::procedural_strand_count(skin, p), 600u);
    EXPECT_EQ(scene::grow_groom(skin, p).strand_count(), 600u);
}

TEST(ProceduralGroom, GravityDroopsAndClumpsGather) {
    const Mesh skin = scene::make_plane({0, 0, 0}, {1, 1}, 4);
    GrowParams p;
    p.count = 2000;
    p.length = 0.2f;
    p.points = 10;
    const auto straight = scene::grow_groom(skin, p);
    // Upward strands with gravity: the tip height shrinks.
    p.gravity = 2.0f;
    const auto droopy = scene::grow_groom(skin, p);
    EXPECT_LT(droopy.points[9].y, straight.points[9].y - 0.02f);
    // Full clumping: the tips of strands in one clump meet at their guide's tip, so the
    // spread of tips is far smaller than that of roots.
    p.gravity = 0;
    p.clump_count = 4;
    p.clump_strength = 1.0f;
    const auto clumped = scene::grow_groom(skin, p);
    std::vector<glm::vec3> tips;
    for (std::size_t s = 0; s < clumped.strand_count(); ++s) tips.push_back(clumped.points[clumped.strand_offsets[s + 1] - 1]);
    std::sort(tips.begin(), tips.end(), [](glm::vec3 a, glm::vec3 b) { return a.x != b.x ? a.x < b.x : a.z < b.z; });
    std::size_t distinct = 1;
    for (std::size_t i = 1; i < tips.size(); ++i) distinct += glm::length(tips[i] - tips[i - 1]) > 1e-5f;
    EXPECT_LE(distinct, 4u);
}

TEST(ProceduralGroom, CurlKeepsTheRootAndCoilsAroundTheCentreLine) {
    const Mesh skin = scene::make_plane({0, 0, 0}, {1, 1}, 1);
    GrowParams p;
    p.count = 10;
    p.length = 1.0f;
    p.points = 65;
    p.curl_radius = 0.1f;
    p.curl_turns = 4;
    const auto g = scene::grow_groom(skin, p);
    p.curl_radius = 0;
    const auto straight = scene::grow_groom(skin, p);
    for (std::size_t s = 0; s < g.strand_count(); ++s) {
        const uint32_t a = g.strand_offsets[s];
        EXPECT_EQ(g.points[a], straight.points[a]);
        float max_off = 0;
        for (uint32_t i = a; i < a + 65; ++i) {
            const glm::vec2 d(g.points[i].x - straight.points[i].x, g.points[i].z - straight.points[i].z);
            max_off = std::max(max_off, glm::length(d));
        }
        // Offset from the centre line is |c(s) - c(0)| <= 2 r and reaches 2 r at half turns.
        EXPECT_LE(max_off, 0.2f + 1e-5f);
        EXPECT_GT(max_off, 0.19f);
    }
}

TEST(ProceduralGroom, BadParametersNameTheParameter) {
    const Mesh skin = scene::make_sphere({0, 0, 0}, 1.0f, 1);
    GrowParams p;
    p.count = 10;
    p.length = 0;
    EXPECT_TRUE(throws_input_error([&] { scene::grow_groom(skin, p); }, {"length"}));
    p.length = 1;
    p.points = 1;
    EXPECT_TRUE(throws_input_error([&] { scene::grow_groom(skin, p); }, {"points"}));
    p.points = 4;
    p.count = 0;
    p.density = 1e12;
    EXPECT_TRUE(throws_input_error([&] { scene::grow_groom(skin, p); }, {"density", "strands"}));
    p.density = 10;
    p.clump_strength = 2;
    EXPECT_TRUE(throws_input_error([&] { scene::grow_groom(skin, p); }, {"clump strength"}));
    Mesh flat = skin;
    for (auto& v : flat.positions) v = glm::vec3(0);
    p.clump_strength = 0;
    EXPECT_TRUE(throws_input_error([&] { scene::grow_groom(flat, p); }, {"no area"}));
}

} // namespace
} // namespace fg::test
