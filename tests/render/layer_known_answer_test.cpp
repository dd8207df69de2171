// The auto layer against a known answer (issue 14 item 2). A flat skin (z = 0) with straight
// strands of diameter d and tilt theta rooted uniformly at random, n_A per unit area, reaching
// height H = 1: for such a Boolean model of thin cylinders the number of strands a ray crosses
// is Poisson, with mean n_A d <sin a>(w) / cos(theta) per unit height crossed, so from height z
//     T(z, w) = exp(-n_A d <sin a>(w) path / cos(theta)),  path = (1 - z) / mu up, z / -mu down,
// sin a = sqrt(1 - (w.t)^2) averaged over the strands' tangents (one tangent: closed form; a
// cone of tangents at uniform azimuth: a 1-D integral, by a 4096-point midpoint rule).
// Per (height, direction) bin, over the same origins on strands near the patch's centre:
//   - ray-traced: host BVH any-hit against the round cones (own strand skipped), the mean of
//     the 0/1 visibilities agrees with the closed form within z * sqrt(T (1 - T) / n) + 0.01,
//     z for a family-wise confidence of 99.9% over every bin of the test (Sidak), 0.01 for
//     what the thin-cylinder formula leaves out (a ray starting inside a neighbour: 0.2%;
//     the one groom's density over the traced region: about 1% of the optical depth);
//   - auto layer: the GLSL (shaders/tests/layer_eval.comp, the gather passes' code) on the
//     table the renderer bakes (render/occlusion_density.h), mean over the same points, within
//     0.02 of the closed form: the bake's 12% strand-to-strand noise in depth averages out but
//     biases exp() up by about tau^2 0.12^2 / 2, and for the cone its sqrt(<sin^2>) stands in
//     for <sin> (under 1% of the depth at 25 degrees).
// The grid layer (render/occlusion_grid.h; occlusion.layer "grid", the default): the GLSL march
// (shaders/tests/layer_grid_eval.comp) on the grid the renderer bakes, its mean exp(-depth)
// over the same rays within kGridTolerance of the closed form (alone, and beyond the hybrid's
// near range), and the same march as its C++ twin (the calibration's) ray by ray.
// The hybrid (occlusion.near_distance): the strands traced over the first kNear layer
// thicknesses (host BVH, tmax), the GLSL layer only beyond (layer_transmittance_beyond). For a
// Boolean model crossings in disjoint parts of the path are independent, so the mean of
// [near clear] x T_beyond has the same closed form: per bin within z * sqrt(T (1 - T) / n) +
// 0.02 (the layer's allowance). Counting the near part's strands again beyond, or missing them,
// moves it by about the near part's depth (0.03-0.1 here). (The calibration is not applied,
// as above; on this finite patch its grazing bins see rays leave through the patch's sides.)
// The bias per bin is printed.
#include "gpu.h"
#include "bvh/segment_bvh.h"
#include "bvh/traverse.h"
#include "occlusion_test_layout.h"
#include "render/occlusion_density.h"
#include "render/occlusion_grid.h"
#include "render/scene_upload.h"
#include "render_layout.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"
#include "vk/pipeline.h"
#include "vk/spirv_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace fg::test {
namespace {

constexpr double kDensity = 400.0; // roots per unit area
constexpr double kSide = 10.0;     // the patch, [-5, 5]^2
constexpr double kCentre = 1.5;    // origins' roots within [-1.5, 1.5]^2 (rays stay in the patch)
constexpr float kRadius = 0.00125f;
constexpr uint32_t kPoints = 4;    // per strand: three segments, so heights span table entries
constexpr int kRaysPerBin = 4000;
constexpr double kNear = 0.25;     // the hybrid's traced range, layer thicknesses (H = 1)
// The grid layer's allowance: its splats blur the slab's two faces over about a voxel (v =
// 0.069 H here), up to sigma v / (2 |mu|) of optical depth per face, 0.05 at mu = 0.4 where T
// is about 0.65. (A depth 10% off everywhere moves these bins by 0.02-0.07.)
constexpr double kGridTolerance = 0.04;

struct Groom {
    render::HairArrays hair;
    std::vector<glm::dvec3> tangents; // per strand
    double cos_tilt = 1;
};

// Tilt theta from +z; `cone`: azimuth uniform at random, else toward +x for every strand.
Groom make_groom(double tilt_deg, bool cone, uint32_t seed) {
    Groom g;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.5 * kSide, 0.5 * kSide), u01(0.0, 1.0);
    const double th = tilt_deg * std::numbers::pi / 180.0;
    g.cos_tilt = std::cos(th);
    const uint32_t n = uint32_t(kDensity * kSide * kSide);
    for (uint32_t s = 0; s < n; ++s) {
        const double phi = cone ? 2.0 * std::numbers::pi * u01(rng) : 0.0;
        const glm::dvec3 t(std::sin(th) * std::cos(phi), std::sin(th) * std::sin(phi), std::cos(th));
        const glm::dvec3 root(u(rng), u(rng), 0.0);
        const uint32_t first = uint32_t(g.hair.points.size());
        g.hair.strand_offsets.push_back(first);
        for (uint32_t i = 0; i < kPoints; ++i) {
            const double h = double(i) / double(kPoints - 1); // normalized height, H = 1
            const glm::dvec3 p = root + t * (h / g.cos_tilt);
            g.hair.points.emplace_back(glm::vec3(p), kRadius);
            g.hair.tangents.emplace_back(glm::vec3(t), float(h));
            g.hair.frames.emplace_back(1.0f, 0.0f, 0.0f, float(h));
            g.hair.point_strand.push_back(s);
        }
        g.hair.strands.emplace_back(first, kPoints, s, 0u);
        g.hair.strand_normals.emplace_back(0.0f, 0.0f, 1.0f, float(1.0 / g.cos_tilt));
        g.tangents.push_back(t);
    }
    g.hair.strand_offsets.push_back(uint32_t(g.hair.points.size()));
    return g;
}

double mean_sin(const Groom& g, bool cone, const glm::dvec3& w) {
    if (!cone) {
        const double c = glm::dot(w, g.tangents[0]);
        return std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    const double st = std::sqrt(1.0 - g.cos_tilt * g.cos_tilt);
    constexpr int kSteps = 4096;
    double sum = 0;
    for (int i = 0; i < kSteps; ++i) {
        const double phi = 2.0 * std::numbers::pi * (i + 0.5) / kSteps;
        const glm::dvec3 t(st * std::cos(phi), st * std::sin(phi), g.cos_tilt);
        const double c = glm::dot(w, t);
        sum += std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    return sum / kSteps;
}

// Two-sided normal quantile for tail probability p (bisection on erfc).
double normal_quantile(double p) {
    double lo = 0, hi = 40;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
    }
    return lo;
}

// One dispatch of a test shader: `in` to its input buffer, the texel views at their bindings,
// one float out per input.
template <class In, class Push>
std::vector<float> run_eval(vk::Context& c, const char* program, const std::vector<In>& in, uint32_t in_binding,
                            uint32_t out_binding, const std::vector<std::pair<uint32_t, const vk::TexelBuffer*>>& texels,
                            const Push& push) {
    vk::Buffer input(c, in.size() * sizeof(In), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device,
                     "eval in");
    vk::Buffer output(c, in.size() * sizeof(float),
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      vk::MemoryUse::Device, "eval out");
    input.upload(std::span<const In>(in));
    std::vector<vk::Binding> bindings = {{in_binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                                         {out_binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}};
    for (const auto& t : texels) bindings.push_back({t.first, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER});
    vk::ComputePipeline pipeline(c, {program, spirv_test::find(program), bindings, {}, sizeof(Push)});
    vk::DescriptorSet set(c, pipeline);
    set.bind(in_binding, input).bind(out_binding, output);
    for (const auto& t : texels) set.bind(t.first, t.second->view);
    vk::CommandBatch batch(c, program);
    batch.fill(output, 0xffffffffu);
    batch.dispatch(set, push, vk::group_count(in.size(), gpu::kOcclusionEvalGroupSize));
    batch.submit_and_wait();
    std::vector<float> out(in.size());
    output.download(out.data(), out.size() * sizeof(float));
    return out;
}

std::vector<float> eval_layer(vk::Context& c, const std::vector<glm::vec4>& table,
                              const std::vector<gpu::LayerEvalIn>& in, float near = 0.0f) {
    const vk::TexelBuffer texels = vk::TexelBuffer::create(c, std::span<const glm::vec4>(table),
                                                           VK_FORMAT_R32G32B32A32_SFLOAT, "layer table");
    return run_eval(c, "test_layer_eval", in, gpu::kLayerEvalBindingInput, gpu::kLayerEvalBindingOutput,
                    {{gpu::kLayerEvalBindingTable, &texels}}, gpu::LayerEvalPush{uint32_t(in.size()), 1.0f, near});
}

// The grid layer's optical depth per ray, by the GLSL march (shaders/tests/layer_grid_eval.comp).
std::vector<float> eval_grid(vk::Context& c, const render::OcclusionGrid& grid, const std::vector<gpu::GridEvalIn>& in) {
    const vk::TexelBuffer bricks = vk::TexelBuffer::create(c, std::span<const uint32_t>(grid.brick_index),
                                                           VK_FORMAT_R32_UINT, "grid bricks");
    const vk::TexelBuffer voxels = vk::TexelBuffer::create(c, std::span<const glm::uvec4>(grid.texels),
                                                           VK_FORMAT_R32G32B32A32_UINT, "grid voxels");
    return run_eval(c, "test_layer_grid_eval", in, gpu::kGridEvalBindingInput, gpu::kGridEvalBindingOutput,
                    {{gpu::kGridEvalBindingBricks, &bricks}, {gpu::kGridEvalBindingVoxels, &voxels}},
                    gpu::GridEvalPush{grid.origin, 1.0f / grid.voxel, grid.voxels, uint32_t(in.size()), grid.ball});
}

struct Direction {
    double mu, azimuth_deg;
};
constexpr double kHeights[] = {0.1, 0.35, 0.6, 0.85};
constexpr Direction kDirections[] = {{1.0, 0},   {0.7, 0},    {0.7, 180}, {0.7, 90}, {0.4, 0},
                                     {0.4, 180}, {0.4, 90},   {-0.6, 0},  {-0.6, 90}};
constexpr int kCases = 2;
constexpr int kBins = kCases * int(std::size(kHeights)) * int(std::size(kDirections));

class LayerKnownAnswer : public GpuTest {
protected:
    void check(const char* name, double tilt_deg, bool cone, uint32_t seed) {
        const Groom g = make_groom(tilt_deg, cone, seed);
        const render::OcclusionDensity density = render::bake_occlusion_density(g.hair, nullptr);
        ASSERT_EQ(density.strand_texels.size(),
                  g.hair.strand_count() * gpu::kLayerHeights * gpu::kLayerEntryTexels);
        const scene::Groom groom = render::groom_of(g.hair);
        const bvh::Bvh bvh = bvh::build_segment_bvh(groom);
        const std::vector<uint32_t> strand_of = bvh::strand_of_points(groom);
        std::vector<uint32_t> central;
        for (uint32_t s = 0; s < g.hair.strand_count(); ++s) {
            const glm::vec4 r = g.hair.points[g.hair.strands[s].x];
            if (std::abs(r.x) < kCentre && std::abs(r.y) < kCentre) central.push_back(s);
        }
        ASSERT_GT(central.size(), 1000u);

        const double z_crit = normal_quantile(1.0 - std::pow(1.0 - 0.001, 1.0 / kBins));
        const double nad = kDensity * 2.0 * kRadius / g.cos_tilt; // n_A d / cos(theta)
        std::mt19937_64 rng(seed * 7919u + 1u);
        std::uniform_int_distribution<std::size_t> pick(0, central.size() - 1);
        std::vector<gpu::LayerEvalIn> queries;
        std::vector<gpu::GridEvalIn> grid_queries, grid_near_queries;
        const render::OcclusionGrid grid = render::bake_occlusion_grid(g.hair, nullptr, 1.0f);
        ASSERT_FALSE(grid.empty());
        std::vector<double> traced_mean, closed;
        std::vector<uint8_t> near_clear; // per query: the hybrid's traced part missed
        for (double z : kHeights)
            for (const Direction& d : kDirections) {
                const double az = d.azimuth_deg * std::numbers::pi / 180.0, st = std::sqrt(1.0 - d.mu * d.mu);
                const glm::dvec3 w(st * std::cos(az), st * std::sin(az), d.mu);
                const double path = d.mu > 0 ? (1.0 - z) / d.mu : z / -d.mu;
                closed.push_back(std::exp(-nad * mean_sin(g, cone, w) * path));
                int visible = 0;
                for (int i = 0; i < kRaysPerBin; ++i) {
                    const uint32_t s = central[pick(rng)];
                    const glm::dvec3 o = glm::dvec3(glm::vec3(g.hair.points[g.hair.strands[s].x])) +
                                         g.tangents[s] * (z / g.cos_tilt);
                    const bvh::Ray ray{glm::vec3(o), glm::vec3(w)};
                    visible += bvh::any_hit(bvh, groom, strand_of, ray, s) ? 0 : 1;
                    near_clear.push_back(bvh::any_hit(bvh, groom, strand_of,
                                                      bvh::Ray{ray.origin, ray.dir, float(kNear)}, s) ? 0 : 1);
                    queries.push_back({glm::vec3(w), float(z), glm::vec3(0, 0, 1), s});
                    grid_queries.push_back({glm::vec3(o), 0.0f, glm::vec3(w), 0.0f});
                    grid_near_queries.push_back({glm::vec3(o), float(kNear) / grid.voxel, glm::vec3(w), 0.0f});
                }
                traced_mean.push_back(double(visible) / kRaysPerBin);
            }
        const std::vector<float> layer = eval_layer(ctx(), density.strand_texels, queries);
        const std::vector<float> beyond = eval_layer(ctx(), density.strand_texels, queries, float(kNear));
        const std::vector<float> grid_tau = eval_grid(ctx(), grid, grid_queries);
        const std::vector<float> grid_beyond = eval_grid(ctx(), grid, grid_near_queries);
        // The GLSL march against its C++ twin (the calibration's), ray by ray: the same but where a
        // sample lands on a voxel face and float rounding (fused multiply-adds) takes the other
        // voxel; such rays must stay rare and the mean must not move.
        double sum_diff = 0;
        std::size_t apart = 0;
        for (std::size_t q = 0; q < grid_queries.size(); ++q) {
            const float host = render::grid_depth(grid, grid_queries[q].origin, grid_queries[q].w, 0.0f);
            const double diff = double(std::abs(host - grid_tau[q])) / (1.0 + host);
            sum_diff += diff;
            apart += diff > 1e-4 ? 1 : 0;
        }
        std::printf("%s: grid voxel %.4f, %u x %u x %u; GLSL against the C++ twin: %zu of %zu rays apart, mean "
                    "|difference| / (1 + depth) %.2e\n", name, grid.voxel, grid.voxels.x, grid.voxels.y,
                    grid.voxels.z, apart, grid_queries.size(), sum_diff / double(grid_queries.size()));
        EXPECT_LE(apart, grid_queries.size() / 200);
        EXPECT_LT(sum_diff / double(grid_queries.size()), 1e-4);

        // The whole column's length times diameter per unit area is n_A L d = n_A d / cos(theta).
        std::printf("%s: R %.3f, l d per unit area: median over strands %.4f, exact %.4f\n", name,
                    density.radius, density.median_depth, nad);
        EXPECT_NEAR(density.median_depth, nad, 0.05 * nad);
        std::printf("    z    mu   azim | closed  traced  layer  hybrid  grid   grid-hybrid | traced-closed (tol)  "
                    "layer-closed (tol)  hybrid-closed (tol)  grid-closed  grid-hybrid-closed\n");
        std::size_t bin = 0;
        for (double z : kHeights)
            for (const Direction& d : kDirections) {
                double layer_mean = 0, hybrid_mean = 0, grid_mean = 0, grid_hybrid_mean = 0;
                for (int i = 0; i < kRaysPerBin; ++i) {
                    const std::size_t q = bin * kRaysPerBin + i;
                    layer_mean += layer[q];
                    hybrid_mean += near_clear[q] ? beyond[q] : 0.0f;
                    grid_mean += std::exp(-double(grid_tau[q]));
                    grid_hybrid_mean += near_clear[q] ? std::exp(-double(grid_beyond[q])) : 0.0;
                }
                layer_mean /= kRaysPerBin;
                hybrid_mean /= kRaysPerBin;
                grid_mean /= kRaysPerBin;
                grid_hybrid_mean /= kRaysPerBin;
                const double t = closed[bin];
                const double sd = std::sqrt(t * (1.0 - t) / kRaysPerBin);
                const double tol_traced = z_crit * sd + 0.01;
                const double tol_layer = 0.02;
                const double tol_hybrid = z_crit * sd + 0.02;
                std::printf(" %.2f %5.2f %6.0f | %.4f  %.4f  %.4f  %.4f  %.4f  %.4f | %+.4f (%.4f)    %+.4f (%.4f)    "
                            "%+.4f (%.4f)  %+.4f  %+.4f\n", z, d.mu, d.azimuth_deg, t, traced_mean[bin], layer_mean,
                            hybrid_mean, grid_mean, grid_hybrid_mean, traced_mean[bin] - t, tol_traced, layer_mean - t, tol_layer,
                            hybrid_mean - t, tol_hybrid, grid_mean - t, grid_hybrid_mean - t);
                EXPECT_NEAR(traced_mean[bin], t, tol_traced) << name << " z " << z << " mu " << d.mu;
                EXPECT_NEAR(layer_mean, t, tol_layer) << name << " z " << z << " mu " << d.mu;
                EXPECT_NEAR(hybrid_mean, t, tol_hybrid) << name << " hybrid, z " << z << " mu " << d.mu;
                EXPECT_NEAR(grid_mean, t, kGridTolerance) << name << " grid, z " << z << " mu " << d.mu;
                EXPECT_NEAR(grid_hybrid_mean, t, z_crit * sd + kGridTolerance)
                    << name << " grid hybrid, z " << z << " mu " << d.mu;
                ++bin;
            }

    }
};

TEST_F(LayerKnownAnswer, CombedStrandsTiltedThirtyDegrees) { check("combed, 30 deg toward +x", 30.0, false, 11); }

TEST_F(LayerKnownAnswer, StrandsOnAConeTwentyFiveDegrees) { check("cone, 25 deg, random azimuth", 25.0, true, 12); }

} // namespace
} // namespace fg::test
