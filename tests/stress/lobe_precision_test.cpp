// The GPU's float cone-shell sampling (lib/cone_shell.glsl through shaders/tests/lobe_eval.comp)
// against the double reference (host/model/cone_shell_ref.h) on fuzzed parameters: random
// bounds with th_min = th_max, bounds at 0 and at pi, out-of-range and swapped bounds, random
// specular views, shifts and widths, random xi including 0 and the largest float below 1.
// model/cone_shell_test.cpp holds the same comparison on a fixed edge-case grid; the error
// budgets here are the ones derived there (u = 2^-24): bounds 4u pi, direction 8u plus the
// bound difference, weight 8u (divided by the half-width for the specular tent), mean 4u.
// Measured on lavapipe, 100k records (seed 2): bounds within 4.7e-7 rad, directions at 0.64 and
// weights at 0.88 of their budgets, mean weights within 2.1e-7 relative.
#include "model/lobe_eval_runner.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace fg::test {
namespace {

using namespace fg::test::lobes;
constexpr float kPiF = std::numbers::pi_v<float>;
constexpr double kU = 0x1p-24;

class LobePrecision : public GpuTest {};

gpu::LobeEvalRecord draw(std::mt19937_64& rng) {
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    auto pick = [&](int n) { return int(std::uniform_int_distribution<int>(0, n - 1)(rng)); };
    auto angle = [&] {
        const float edges[] = {0.0f, kPiF, kPiF / 2, 1e-6f, kPiF - 1e-6f, -0.3f, 3.5f};
        return pick(3) == 0 ? edges[pick(7)] : u01(rng) * kPiF;
    };
    auto xi = [&] {
        const float edges[] = {0.0f, 0x1p-24f, 0.5f, 0x1.fffffep-1f};
        return pick(5) == 0 ? edges[pick(4)] : u01(rng);
    };
    gpu::LobeEvalRecord r;
    const uint32_t lobe = pick(2) ? gpu::kLobeDiffuse : gpu::kLobeSpecular;
    if (pick(3) == 0) { // a specular shell from a view
        const float tv = angle(), pv = u01(rng) * 6.2831853f;
        const glm::vec3 view(std::sin(tv) * std::cos(pv), std::sin(tv) * std::sin(pv), std::cos(tv));
        const float hw = pick(4) == 0 ? 0.0f : u01(rng) * kPiF / 2;
        r = specular_record(view * (0.5f + 2.0f * u01(rng)), u01(rng) - 0.5f, hw, pick(2) == 1);
        r.lobe = lobe;
    } else {
        float a = angle(), b = pick(3) == 0 ? a : angle();
        if (pick(4) != 0 && a > b) std::swap(a, b); // sometimes swapped on purpose
        r = bounds_record(a, b, lobe, pick(2) == 1);
    }
    r.xi1 = xi();
    r.xi2 = xi();
    return r;
}

TEST_F(LobePrecision, FloatSamplingMatchesTheDoubleReferenceOnFuzzedParameters) {
    std::mt19937_64 rng(2);
    std::vector<gpu::LobeEvalRecord> records(100000);
    for (auto& r : records) r = draw(rng);
    const auto out = run_lobe_eval<gpu::LobeEvalOut>(ctx(), records, 1, false);
    double worst_bounds = 0.0, worst_dir = 0.0, worst_w = 0.0, worst_mean = 0.0;
    std::size_t compared = 0, failures = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const gpu::LobeEvalRecord& r = records[i];
        const gpu::LobeEvalOut& o = out[i];
        const model::ConeShell s = reference_shell(r);
        const model::Lobe lobe = model::Lobe(r.lobe);
        std::string problem;
        const bool finite = std::isfinite(o.dir.x) && std::isfinite(o.dir.y) && std::isfinite(o.dir.z) &&
                            std::isfinite(o.weight) && std::isfinite(o.pdf) && std::isfinite(o.mean) &&
                            o.weight >= 0.0f;
        if (!finite) problem = "non-finite or negative output";
        const double db = std::max(std::abs(o.th_min - s.th_min), std::abs(o.th_max - s.th_max));
        worst_bounds = std::max(worst_bounds, db);
        if (db > 4 * kU * std::numbers::pi) problem = "bounds";
        // At the thin-shell threshold the two sides may classify differently (a delta or not).
        if (problem.empty() && s.thin == (o.th_max - o.th_min <= 2 * gpu::kConeShellThinHalfWidth)) {
            ++compared;
            const glm::dvec3 ref = model::cone_shell_direction(s, double(o.xi1), double(r.xi2));
            const double dd = glm::length(glm::dvec3(o.dir) - ref);
            worst_dir = std::max(worst_dir, dd / (8 * kU + db));
            if (dd > 8 * kU + db) problem = "direction";
            const double dw = std::abs(o.weight - model::lobe_weight(s, lobe, glm::dvec3(o.dir)));
            const double w_tol = 8 * kU * (1.0 + (lobe == model::Lobe::Specular && !s.thin ? 1.0 / s.h : 0.0));
            worst_w = std::max(worst_w, dw / w_tol);
            if (dw > w_tol) problem = "weight";
            const double dm = std::abs(o.mean / model::lobe_mean_weight(s, lobe) - 1.0);
            worst_mean = std::max(worst_mean, dm);
            if (dm > 4 * kU) problem = "mean weight";
        }
        if (!problem.empty() && ++failures <= 10)
            ADD_FAILURE() << problem << ": record " << i << " th " << r.th_min << ".." << r.th_max
                          << " mode " << r.shell_mode << " lobe " << r.lobe << " IS " << r.importance
                          << " xi " << r.xi1 << "," << r.xi2 << " -> th " << o.th_min << ".."
                          << o.th_max << " dir " << o.dir.x << "," << o.dir.y << "," << o.dir.z
                          << " weight " << o.weight;
    }
    std::printf("cone shells, %zu records (%zu compared past the thin threshold): bounds %.2e rad, "
                "direction %.2f, weight %.2f, of their budgets; mean weight %.2e relative\n",
                records.size(), compared, worst_bounds, worst_dir, worst_w, worst_mean);
    EXPECT_GT(compared, records.size() * 9 / 10);
}

} // namespace
} // namespace fg::test
