// The GPU's float volumetric transmittance (lib/volumetric_occlusion.glsl, run through
// shaders/tests/occlusion_eval.comp) against the double reference
// (host/model/volumetric_occlusion_ref.h) on fuzzed inputs: heights 0 to 1 and beyond,
// cosines at and near 0 of either sign, densities 0 to 1e6.
//
// Error model, with u = 2^-24 and x = density * thickness / |mu| the optical depth: the float
// x carries 3 roundings (product, 1 - h, quotient), so T = exp(-x) is off by x * 3u relative,
// plus the device's exp (Vulkan allows 3 + 2|x| ulp): bound (8 + 6x) u relative where
// T >= 1e-4 (below that the gather skips the ray, hair_gather.glsl), 1e-6 absolute elsewhere.
// Measured on lavapipe over 200k inputs (seed 1), 98k of them with T >= 1e-4: worst relative
// error 1.4e-6 (at x = 8.6, 0.40 of the bound), worst absolute error below 1e-4 1.1e-10; never
// NaN, never outside [0, 1].
#include "model/lobe_test_util.h"
#include "model/volumetric_occlusion_ref.h"
#include "occlusion_test_layout.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace fg::test {
namespace {

class OcclusionPrecision : public GpuTest {};

gpu::OcclusionEvalIn draw(std::mt19937_64& rng) {
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    auto pick = [&](int n) { return int(std::uniform_int_distribution<int>(0, n - 1)(rng)); };
    gpu::OcclusionEvalIn in{};
    const float heights[] = {0.0f, 1.0f, 0x1p-24f, 1.0f - 0x1p-24f, -0.5f, 1.5f, 1e6f, -1e6f};
    in.h = pick(3) == 0 ? heights[pick(8)] : (pick(4) == 0 ? u01(rng) * 3.0f - 1.0f : u01(rng));
    const float sign = pick(2) ? 1.0f : -1.0f;
    const float mus[] = {0.0f, -0.0f, 1e-38f, 1e-30f, 1e-7f, 1e-3f, 1.0f};
    in.mu = pick(3) == 0 ? sign * mus[pick(7)]
                         : sign * (pick(2) ? u01(rng) : std::pow(10.0f, -7.0f * u01(rng)));
    const int dk = pick(4);
    in.density = dk == 0 ? 0.0f : dk == 1 ? 1e6f : std::pow(10.0f, 9.0f * u01(rng) - 3.0f);
    return in;
}

TEST_F(OcclusionPrecision, FloatTransmittanceMatchesTheDoubleReferenceOnFuzzedInputs) {
    std::mt19937_64 rng(1);
    std::vector<gpu::OcclusionEvalIn> in(200000);
    for (auto& v : in) v = draw(rng);
    const gpu::OcclusionEvalPush push{uint32_t(in.size())};
    const std::vector<float> out = lobes::run_program<float, gpu::OcclusionEvalIn>(
        ctx(), "test_occlusion_eval", gpu::kOcclusionEvalBindingInput,
        gpu::kOcclusionEvalBindingOutput, std::span<const gpu::OcclusionEvalIn>(in), in.size(),
        push, in.size(), gpu::kOcclusionEvalGroupSize);
    constexpr double u = 0x1p-24;
    double worst_rel = 0.0, worst_rel_of_bound = 0.0, worst_abs = 0.0, worst_rel_x = 0.0;
    std::size_t checked_rel = 0, failures = 0;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const gpu::OcclusionEvalIn& v = in[i];
        const double ref = model::volumetric_transmittance(v.h, v.mu, v.density);
        const double got = out[i];
        const bool in_range = std::isfinite(got) && got >= 0.0 && got <= 1.0;
        bool ok = in_range;
        if (ref >= 1e-4) {
            const double hc = std::clamp(double(v.h), 0.0, 1.0);
            const double depth = double(v.density) * (v.mu > 0.0f ? 1.0 - hc : hc);
            const double x = depth == 0.0 ? 0.0 : depth / std::abs(double(v.mu));
            const double rel = std::abs(got / ref - 1.0), bound = (8.0 + 6.0 * x) * u;
            ++checked_rel;
            if (rel > worst_rel) {
                worst_rel = rel;
                worst_rel_x = x;
            }
            worst_rel_of_bound = std::max(worst_rel_of_bound, rel / bound);
            ok = ok && rel <= bound;
        } else {
            const double a = std::abs(got - ref);
            worst_abs = std::max(worst_abs, a);
            ok = ok && a <= 1e-6;
        }
        if (!ok && ++failures <= 10)
            ADD_FAILURE() << "h " << v.h << " mu " << v.mu << " density " << v.density << ": GPU "
                          << got << ", reference " << ref;
    }
    std::printf("volumetric transmittance, %zu inputs (%zu with T >= 1e-4): worst relative error "
                "%.2e (x = %.3g, %.2f of the bound), worst absolute error below 1e-4 %.2e\n",
                in.size(), checked_rel, worst_rel, worst_rel_x, worst_rel_of_bound, worst_abs);
    EXPECT_GT(checked_rel, in.size() / 4); // the draws must reach the range that matters
}

} // namespace
} // namespace fg::test
