// The grid layer's march (render/occlusion_grid.h, lib/layer_grid.glsl) ends where its ray leaves
// the fur's ball: the ball must hold every voxel with fur whole, and the depth must be the one the
// full march (to the box's end) finds, to the bit, for rays from everywhere in every direction,
// those grazing the ball and those from far outside the box included.
#include "render/occlusion_grid.h"
#include "render/render_input.h"
#include "render_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <utility>

namespace fg::test {
namespace {

// Strands standing out of a unit sphere, tilted at random: a ball fits the fur closely, so many
// rays leave it long before the box.
render::HairArrays sphere_fur(uint32_t strands, uint32_t seed) {
    render::HairArrays h;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    constexpr uint32_t kPoints = 5;
    for (uint32_t s = 0; s < strands; ++s) {
        const double z = 2.0 * u01(rng) - 1.0, phi = 2.0 * std::numbers::pi * u01(rng);
        const glm::dvec3 n(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
        const glm::dvec3 side = glm::normalize(glm::cross(n, std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
        const glm::dvec3 dir = glm::normalize(n + 0.5 * u01(rng) * side);
        const uint32_t first = uint32_t(h.points.size());
        h.strand_offsets.push_back(first);
        for (uint32_t i = 0; i < kPoints; ++i) {
            const double t = double(i) / double(kPoints - 1);
            h.points.emplace_back(glm::vec3(n + dir * (0.3 * t)), 0.004f);
            h.tangents.emplace_back(glm::vec3(dir), float(t));
            h.frames.emplace_back(1.0f, 0.0f, 0.0f, float(t));
            h.point_strand.push_back(s);
        }
        h.strands.emplace_back(first, kPoints, s, 0u);
        h.strand_normals.emplace_back(glm::vec3(n), 1.0f);
    }
    h.strand_offsets.push_back(uint32_t(h.points.size()));
    return h;
}

uint32_t bits_of(float x) {
    uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

glm::vec3 random_unit(std::mt19937_64& rng) {
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const float z = 2.0f * u01(rng) - 1.0f, phi = 2.0f * std::numbers::pi_v<float> * u01(rng);
    const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return glm::normalize(glm::vec3(s * std::cos(phi), s * std::sin(phi), z));
}

TEST(GridMarch, TheFurBallHoldsEveryVoxelWithFurWhole) {
    const render::OcclusionGrid grid = render::bake_occlusion_grid(sphere_fur(4000, 3), nullptr, 0.3f);
    ASSERT_FALSE(grid.empty());
    const glm::dvec3 centre(glm::vec3(grid.ball));
    const uint32_t side = gpu::kLayerBrickSide, per_brick = side * side * side;
    const glm::uvec3 n = grid.voxels / side;
    double farthest = 0;
    std::size_t with_fur = 0;
    for (uint32_t b = 0; b < grid.brick_index.size(); ++b) {
        if (grid.brick_index[b] == 0) continue;
        const glm::uvec3 bc(b % n.x, b / n.x % n.y, b / (n.x * n.y));
        for (uint32_t v = 0; v < per_brick; ++v) {
            const glm::uvec4 t = grid.texels[std::size_t(grid.brick_index[b] - 1) * per_brick + v];
            if (t == glm::uvec4(0u)) continue;
            ++with_fur;
            const glm::dvec3 c(bc * side + glm::uvec3(v % side, v / side % side, v / (side * side)));
            for (int k = 0; k < 8; ++k)
                farthest = std::max(farthest, glm::length(c + glm::dvec3(k & 1, (k >> 1) & 1, k >> 2) - centre));
        }
    }
    std::printf("%zu voxels with fur; the farthest corner %.6f voxels from the centre, radius %.6f, box %u x %u x %u\n",
                with_fur, farthest, double(grid.ball.w), grid.voxels.x, grid.voxels.y, grid.voxels.z);
    EXPECT_GT(with_fur, 1000u);
    EXPECT_LE(farthest, double(grid.ball.w));
    // Tight: the fur reaches the ball (to within 1e-3 voxels), and the ball is smaller than the
    // box's own (the saving).
    EXPECT_GT(farthest, double(grid.ball.w) - 1e-3);
    EXPECT_LT(double(grid.ball.w), 0.5 * glm::length(glm::vec3(grid.voxels)) - 1.0);
}

TEST(GridMarch, EndsWhereItLeavesTheFurBallWithTheFullMarchsDepth) {
    const render::OcclusionGrid grid = render::bake_occlusion_grid(sphere_fur(4000, 3), nullptr, 0.3f);
    ASSERT_FALSE(grid.empty());
    render::OcclusionGrid full = grid; // a ball no ray leaves: the march ends at the box
    full.ball.w = std::numeric_limits<float>::infinity();
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    const glm::vec3 size = glm::vec3(grid.voxels) * grid.voxel;
    const glm::vec3 centre = grid.origin + glm::vec3(grid.ball) * grid.voxel;
    const float radius = grid.ball.w * grid.voxel;
    uint32_t marches = 0, through_fur = 0, grazing_fur = 0;
    for (int r = 0; r < 200000; ++r) {
        glm::vec3 o, w = random_unit(rng);
        const bool grazing = r % 2 == 1;
        if (!grazing) {
            // Origins over the box and a little beyond; one ray in eight on an axis plane or
            // line, with +0 or -0 in its flat components.
            o = grid.origin - 0.1f * size + 1.2f * size * glm::vec3(u01(rng), u01(rng), u01(rng));
            if (r % 16 == 0)
                for (int a = 0; a < 3; ++a)
                    if (u01(rng) < 0.5f) w[a] = u01(rng) < 0.5f ? 0.0f : -0.0f;
            if (!(glm::length(w) > 0.0f)) continue;
            w = glm::normalize(w);
        } else {
            // Lines passing the centre from 3.5 voxels inside the ball's radius to half a voxel
            // outside it, from up to 50 box sizes away (before, on or past the tangent point).
            const glm::vec3 side = glm::normalize(glm::cross(w, random_unit(rng)));
            const float offset = radius + (4.0f * u01(rng) - 3.5f) * grid.voxel;
            const float back = (u01(rng) < 0.2f ? 50.0f : 1.0f) * (2.0f * u01(rng) - 1.0f) * glm::length(size);
            o = centre + offset * side - back * w;
        }
        // The whole path, one stopped early, and the hybrid's (starting past a near range).
        for (const auto& [start, stop] : {std::pair{0.0f, 1e30f}, std::pair{0.0f, 2.0f}, std::pair{3.0f * grid.voxel, 1e30f}}) {
            const float got = render::grid_depth(grid, o, w, start, stop);
            const float want = render::grid_depth(full, o, w, start, stop);
            ASSERT_EQ(bits_of(got), bits_of(want)) << "ray " << r << " from (" << o.x << ", " << o.y << ", " << o.z
                                                   << ") along (" << w.x << ", " << w.y << ", " << w.z << "), start " << start;
            ++marches;
        }
        const bool fur = render::grid_depth(full, o, w, 0.0f) > 0.0f;
        through_fur += fur ? 1 : 0;
        grazing_fur += fur && grazing ? 1 : 0;
    }
    std::printf("%u marches the same to the bit; of 200000 rays %u cross fur, %u of them grazing the ball\n", marches,
                through_fur, grazing_fur);
    EXPECT_GT(through_fur, 20000u); // the comparison compares depths, not zeros
    EXPECT_GT(grazing_fur, 5000u);  // and grazing rays that meet the outermost fur
}

} // namespace
} // namespace fg::test
