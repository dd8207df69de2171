// Where the fur layer lies (render/fur_coverage.h): 1 under the fur, 0 on bare skin farther than
// the radius from any root, a fade in between; R follows the roots' spacing where they grow;
// robust to no roots, lone far strands and non-finite roots.
#include "render/fur_coverage.h"
#include "scene/procedural_skin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace fg::test {
namespace {

// Roots uniform at random over the part of [-10, 10]^2 (plane y = 0) with x < x_max.
std::vector<glm::vec3> random_roots(std::size_t n, float x_max, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    std::vector<glm::vec3> out;
    while (out.size() < n) {
        const glm::vec3 p(u(rng), 0.0f, u(rng));
        if (p.x < x_max) out.push_back(p);
    }
    return out;
}

// Vertices whose whole disc of radius r lies inside the plane [-10, 10]^2 and in x < x_max - r.
bool interior(const glm::vec3& p, double r, double x_max) {
    return std::abs(p.z) < 10.0 - r && p.x > -10.0 + r && p.x < x_max - r;
}

TEST(FurCoverage, OneUnderTheFurZeroOnBareSkinAFadeBetween) {
    const scene::Mesh plane = scene::make_plane({0, 0, 0}, {20, 20}, 100); // vertices every 0.2
    // 80,000 roots on the left half (400 per unit area). R follows their density there, not the
    // whole plane's: about 32 roots in pi R^2.
    const auto roots = random_roots(80000, 0.0f, 7);
    const render::FurCoverage c = render::fur_coverage(plane, roots);
    const double r_want = std::sqrt(render::kTypicalRoots / (std::numbers::pi * 400.0));
    EXPECT_NEAR(c.radius, r_want, 0.15 * r_want);
    EXPECT_NEAR(c.typical, render::kTypicalRoots, 0.25 * render::kTypicalRoots);
    std::size_t under = 0, full = 0, edge = 0;
    double edge_sum = 0.0;
    for (std::size_t i = 0; i < plane.positions.size(); ++i) {
        const glm::vec3 p = plane.positions[i];
        const float v = c.vertex[i];
        EXPECT_GE(v, 0.0f);
        EXPECT_LE(v, 1.0f);
        if (interior(p, c.radius, 0.0)) {
            // Poisson counts of mean ~32: below 1 with probability 1e-3, below 0.5 with 1e-7.
            ++under;
            full += v == 1.0f;
            EXPECT_GE(v, 0.5f) << p.x << " " << p.z;
        }
        if (p.x > c.radius) { // no root within R
            EXPECT_EQ(v, 0.0f) << p.x << " " << p.z;
        }
        if (std::abs(p.x) < 1e-4f && std::abs(p.z) < 9.0f) {
            edge_sum += v; // half the disc over roots: half the typical count, coverage ~1
            ++edge;
        }
    }
    ASSERT_GT(under, 3000u);
    EXPECT_GE(double(full) / double(under), 0.99);
    ASSERT_GT(edge, 0u);
    EXPECT_GT(edge_sum / double(edge), 0.7);
}

TEST(FurCoverage, SparseGuideStrandsGetARadiusToMatch) {
    const scene::Mesh plane = scene::make_plane({0, 0, 0}, {20, 20}, 100);
    // 400 roots over the whole plane, 1 per unit area: R about 3.2 (the dense case's 0.16 would
    // see 0.08 roots), and the plane is covered.
    const auto roots = random_roots(400, 100.0f, 11);
    const render::FurCoverage c = render::fur_coverage(plane, roots);
    const double r_want = std::sqrt(render::kTypicalRoots / std::numbers::pi);
    EXPECT_NEAR(c.radius, r_want, 0.25 * r_want);
    std::size_t full = 0, n = 0;
    for (std::size_t i = 0; i < plane.positions.size(); ++i) {
        if (!interior(plane.positions[i], c.radius, 10.0)) continue;
        ++n;
        full += c.vertex[i] == 1.0f;
    }
    ASSERT_GT(n, 1000u);
    // Neighbouring vertices share most of their disc, so counts are correlated: 97%, not 99.9%.
    EXPECT_GE(double(full) / double(n), 0.97);
}

TEST(FurCoverage, NoRootsLoneFarStrandsAndNonFiniteRoots) {
    const scene::Mesh plane = scene::make_plane({0, 0, 0}, {20, 20}, 10);
    const render::FurCoverage none = render::fur_coverage(plane, {});
    ASSERT_EQ(none.vertex.size(), plane.positions.size());
    for (float v : none.vertex) EXPECT_EQ(v, 0.0f);

    // A strand rooted far off the skin (beyond 1.5 r0, r0 = sqrt(32 * 400 / pi) = 64) covers
    // nothing.
    const std::vector<glm::vec3> far{{900.0f, 0.0f, 900.0f}};
    for (float v : render::fur_coverage(plane, far).vertex) EXPECT_EQ(v, 0.0f);

    // Non-finite roots are ignored, not counted and not poisoning the grid.
    const auto roots = random_roots(4000, 100.0f, 3);
    const render::FurCoverage c = render::fur_coverage(plane, roots);
    std::vector<glm::vec3> bad = roots;
    bad.push_back({std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f});
    bad.push_back({std::numeric_limits<float>::infinity(), 0.0f, 0.0f});
    const render::FurCoverage cb = render::fur_coverage(plane, bad);
    EXPECT_EQ(cb.vertex, c.vertex);
    EXPECT_EQ(cb.radius, c.radius);
}

} // namespace
} // namespace fg::test
