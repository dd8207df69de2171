// Lobe integrals (docs/model.md 1.3, 1.4): the normalized lobe integral
//     L_lobe = Int w L dw / Int w dw
// estimated from GLSL samples (shaders/tests/lobe_eval.comp on the test device), by the unbiased
// estimator mean(q L) and the self-normalized sum(q L) / sum(q) of cone_shell.glsl, against a
// double-precision quadrature, under uniform light (the furnace) and two analytic non-uniform
// radiance fields; Kajiya-Kay's lobes beside them; and the variance of raised-triangular vs
// uniform sampling, measured and predicted.
//
// Every statistical check uses fixed seeds, so each outcome is deterministic (no flakes); the
// bounds are 5 standard errors (two-sided normal tail 5.7e-7 per check, < 1e-4 over the ~150
// checks here), plus a float floor of 1e-6 relative where a standard error can vanish.
#include "lobe_eval_runner.h"
#include "model/kajiya_kay_ref.h"
#include "model/raised_triangular_ref.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace fg::test {
namespace {

using namespace fg::test::lobes;
constexpr double kPi = std::numbers::pi;
constexpr float kPiF = std::numbers::pi_v<float>;

glm::vec3 view_at(double theta, double azimuth) {
    return {float(std::sin(theta) * std::cos(azimuth)), float(std::sin(theta) * std::sin(azimuth)),
            float(std::cos(theta))};
}

struct Case {
    std::string name;
    gpu::LobeEvalRecord rec;
};

// The cone-shell lobes under test, each with uniform and raised-triangular xi1.
std::vector<Case> shell_cases() {
    std::vector<Case> base = {
        {"diffuse [0, pi]", bounds_record(0.0f, kPiF, gpu::kLobeDiffuse, false)},
        {"diffuse [0.4, 1.3]", bounds_record(0.4f, 1.3f, gpu::kLobeDiffuse, false)},
        {"diffuse [2.2, pi]", bounds_record(2.2f, kPiF, gpu::kLobeDiffuse, false)},
        {"diffuse [0, 0.35]", bounds_record(0.0f, 0.35f, gpu::kLobeDiffuse, false)},
        {"specular V 1.1 shift 0.08 hw 0.35",
         specular_record(view_at(1.1, 0.4), 0.08f, 0.35f, false)},
        {"specular V 0.2 hw 0.5 (clamped)", specular_record(view_at(0.2, 2.0), 0.0f, 0.5f, false)},
        {"specular [1.0, 1.02]", bounds_record(1.0f, 1.02f, gpu::kLobeSpecular, false)},
        {"diffuse thin 0.9", bounds_record(0.9f, 0.9f, gpu::kLobeDiffuse, false)},
        {"specular thin V 0.7", specular_record(view_at(0.7, 1.0), 0.0f, 0.0f, false)},
    };
    std::vector<Case> cases;
    for (const Case& c : base)
        for (bool is : {false, true}) {
            Case k = c;
            k.rec.importance = is ? 1u : 0u;
            k.name += is ? ", raised-triangular" : ", uniform";
            cases.push_back(k);
        }
    return cases;
}

gpu::LobeEvalRecord kajiya_kay_record(uint32_t lobe, glm::vec3 view, float exponent) {
    gpu::LobeEvalRecord r = bounds_record(0.0f, kPiF, lobe, false);
    r.view = view;
    r.exponent = exponent;
    return r;
}

// Int w L dw / Int w dw by quadrature, the weight from the double reference; thin shells: the
// azimuthal average of L on the cone (the h -> 0 limit).
double quadrature_lobe(const gpu::LobeEvalRecord& r, Light light) {
    if (r.lobe == gpu::kLobeEvalKajiyaKayDiffuse || r.lobe == gpu::kLobeEvalKajiyaKaySpecular) {
        const bool diffuse = r.lobe == gpu::kLobeEvalKajiyaKayDiffuse;
        const glm::dvec3 v(r.view);
        auto w = [&](glm::dvec3 d) {
            return diffuse ? model::kajiya_kay_diffuse_weight(d)
                           : model::kajiya_kay_specular_weight(d, v, r.exponent);
        };
        const double tr = kPi - model::theta_of(v); // kinks of max(0, cos(th - tr)) at tr -+ pi/2
        std::vector<double> breaks{0.0, kPi};
        for (double b : {tr - kPi / 2, tr, tr + kPi / 2})
            if (b > 0.0 && b < kPi)
                breaks.push_back(b);
        return sphere_band_integral(
                   breaks, [&](glm::dvec3 d) { return w(d) * radiance(light, d); }, 96) /
               sphere_band_integral(breaks, w, 96);
    }
    const model::ConeShell s = reference_shell(r);
    const model::Lobe lobe = model::Lobe(r.lobe);
    if (s.thin) {
        const int n = 4096;
        double sum = 0.0;
        for (int k = 0; k < n; ++k) {
            const double ph = 2.0 * kPi * (k + 0.5) / n;
            sum += radiance(light, {std::sin(s.th_mid) * std::cos(ph),
                                    std::sin(s.th_mid) * std::sin(ph), std::cos(s.th_mid)});
        }
        return sum / n;
    }
    const std::vector<double> breaks{s.th_min, s.th_mid, s.th_max};
    return sphere_band_integral(
               breaks,
               [&](glm::dvec3 d) { return model::lobe_weight(s, lobe, d) * radiance(light, d); }) /
           model::lobe_integral(s, lobe);
}

// The per-sample variance of q L under the record's sampler, by quadrature:
// E[(q L)^2] = (1/Omega) Int (w L / mean)^2 / p(u(th)) dw, minus L_lobe^2.
double quadrature_variance(const gpu::LobeEvalRecord& r, Light light) {
    const model::ConeShell s = reference_shell(r);
    const model::Lobe lobe = model::Lobe(r.lobe);
    const double mean = model::lobe_mean_weight(s, lobe), omega = model::solid_angle(s);
    const double cos_max = std::cos(s.th_max);
    auto f = [&](glm::dvec3 d) {
        const double p =
            r.importance
                ? model::raised_triangular_pdf(std::clamp((d.z - cos_max) / s.dcos, 0.0, 1.0))
                : 1.0;
        const double x = model::lobe_weight(s, lobe, d) * radiance(light, d) / mean;
        return x * x / p;
    };
    const double l = quadrature_lobe(r, light);
    return sphere_band_integral({s.th_min, s.th_mid, s.th_max}, f) / omega - l * l;
}

struct Estimate {
    double unbiased = 0.0, unbiased_se = 0.0; // mean(q L) and its standard error
    double ratio = 0.0, ratio_se = 0.0;       // sum(q L) / sum(q), delta-method standard error
    double var = 0.0, var_se = 0.0;           // per-sample variance of q L and its standard error
};

Estimate estimate(const gpu::LobeEvalOut* o, std::size_t count, Light light) {
    const double n = double(count);
    std::vector<double> l(count);
    double sq = 0.0, sql = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
        l[j] = radiance(light, glm::dvec3(o[j].dir));
        sq += o[j].sample_weight;
        sql += o[j].sample_weight * l[j];
    }
    Estimate e;
    e.unbiased = sql / n;
    e.ratio = sql / sq;
    double m2 = 0.0, m4 = 0.0, r2 = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
        const double q = o[j].sample_weight;
        const double x = q * l[j] - e.unbiased, y = q * (l[j] - e.ratio);
        m2 += x * x;
        m4 += x * x * x * x;
        r2 += y * y;
    }
    e.var = m2 / (n - 1);
    e.unbiased_se = std::sqrt(e.var / n);
    e.ratio_se = std::sqrt(r2) / sq;
    e.var_se = std::sqrt(std::max(0.0, m4 / n - (m2 / n) * (m2 / n)) / n);
    return e;
}

constexpr uint32_t kSamples = 1u << 16;

class LobeIntegralGpu : public GpuTest {};

TEST_F(LobeIntegralGpu, EstimatesConvergeToTheQuadratureUnderUniformAndNonUniformLight) {
    std::vector<Case> cases = shell_cases();
    cases.push_back(
        {"Kajiya-Kay diffuse", kajiya_kay_record(gpu::kLobeEvalKajiyaKayDiffuse, {}, 0.0f)});
    cases.push_back({"Kajiya-Kay specular n=20 V 1.1",
                     kajiya_kay_record(gpu::kLobeEvalKajiyaKaySpecular, view_at(1.1, 0.4), 20.0f)});
    std::vector<gpu::LobeEvalRecord> records;
    for (std::size_t i = 0; i < cases.size(); ++i)
        records.push_back(hashed(cases[i].rec, 0x9000u + uint32_t(i)));
    // Kajiya-Kay diffuse draws the same xi as the full-sphere uniform diffuse shell (record 0).
    records[cases.size() - 2].seed = records[0].seed;
    const auto out = run_lobe_eval<gpu::LobeEvalOut>(ctx(), records, kSamples, false);

    for (std::size_t i = 0; i < cases.size(); ++i) {
        const gpu::LobeEvalOut* o = &out[i * kSamples];
        const bool kk_specular = records[i].lobe == gpu::kLobeEvalKajiyaKaySpecular;
        for (Light light : {Light::Uniform, Light::Polynomial, Light::Sky}) {
            const double q = quadrature_lobe(records[i], light);
            const Estimate e = estimate(o, kSamples, light);
            const double floor = 1e-6 * std::abs(q);
            if (!kk_specular) { // the unbiased estimator needs the analytic mean
                EXPECT_NEAR(e.unbiased, q, 5 * e.unbiased_se + floor)
                    << cases[i].name << ", " << light_name(light) << " light: unbiased";
            }
            EXPECT_NEAR(e.ratio, q, 5 * e.ratio_se + floor)
                << cases[i].name << ", " << light_name(light) << " light: self-normalized";
            if (kk_specular)
                std::printf("%-52s %-10s quad %.6f  self-norm %.6f +- %.1e\n",
                            cases[i].name.c_str(), light_name(light), q, e.ratio, e.ratio_se);
            else
                std::printf(
                    "%-52s %-10s quad %.6f  unbiased %.6f +- %.1e  self-norm %.6f +- %.1e\n",
                    cases[i].name.c_str(), light_name(light), q, e.unbiased, e.unbiased_se, e.ratio,
                    e.ratio_se);
        }
    }

    // The full-sphere diffuse shell is Kajiya-Kay's diffuse: same directions from the same xi,
    // weights cos(th - pi/2) = sin th to a few roundings (cos(float(pi)/2) = -4.4e-8 included).
    const gpu::LobeEvalOut* cs = &out[0];
    const gpu::LobeEvalOut* kk = &out[(cases.size() - 2) * kSamples];
    double worst = 0.0;
    for (uint32_t j = 0; j < kSamples; ++j) {
        ASSERT_EQ(cs[j].dir, kk[j].dir) << j;
        worst = std::max(worst, double(std::abs(cs[j].weight - kk[j].weight)));
        // And their analytic means agree (pi/4), so the sample weights do too.
        ASSERT_NEAR(cs[j].sample_weight, kk[j].sample_weight, 1e-6) << j;
    }
    EXPECT_LE(worst, 4 * 0x1p-24);
    EXPECT_NEAR(cs[0].mean, kPi / 4, 1e-7);
}

TEST_F(LobeIntegralGpu, FurnaceOfCanonicalStratifiedSamplesIsOneWithinOnePerMille) {
    // Uniform light: L_lobe = 1 exactly, so the unbiased estimator must average q to 1. With a
    // canonical strand set of n = 16384 (n-rooks in xi1) and q a function of xi1 alone, the
    // error is at most TV(q) / n, q's total variation over [0, 1] being below 5 for every lobe
    // here (peak <= 1 / (mean p) < 2.5, up and down once): < 3.1e-4 guaranteed, 1e-3 asserted.
    // Thin shells are exactly 1 (every q is 1).
    constexpr uint32_t n = 16384;
    std::vector<Case> cases = shell_cases();
    cases.push_back(
        {"Kajiya-Kay diffuse", kajiya_kay_record(gpu::kLobeEvalKajiyaKayDiffuse, {}, 0.0f)});
    std::vector<gpu::LobeEvalRecord> records;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        gpu::LobeEvalRecord r = cases[i].rec;
        r.xi_mode = gpu::kLobeEvalXiStrand;
        r.seed = 77u + uint32_t(i); // strand id
        r.set_size = n;
        records.push_back(r);
    }
    const auto out = run_lobe_eval<gpu::LobeEvalOut>(ctx(), records, n, false);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        double sum = 0.0;
        for (uint32_t j = 0; j < n; ++j)
            sum += out[i * n + j].sample_weight;
        const double furnace = sum / n;
        const bool thin =
            records[i].lobe < gpu::kLobeEvalKajiyaKayDiffuse && reference_shell(records[i]).thin;
        if (thin) {
            EXPECT_EQ(furnace, 1.0) << cases[i].name;
        } else {
            EXPECT_NEAR(furnace, 1.0, 1e-3) << cases[i].name;
        }
        std::printf("furnace %-52s %.7f\n", cases[i].name.c_str(), furnace);
    }
}

TEST_F(LobeIntegralGpu, RaisedTriangularVersusUniformVarianceMatchesItsPrediction) {
    // Per-sample variance of q L for the full-sphere diffuse lobe (importance sampling's default)
    // and one specular shell, uniform vs raised-triangular xi1, under the three lights: measured
    // on the device, predicted by quadrature. The direction of the ratio is asserted only where
    // the prediction puts it more than 5 standard errors from 1.
    struct Pair {
        std::string name;
        gpu::LobeEvalRecord rec;
    };
    const std::vector<Pair> pairs = {
        {"diffuse [0, pi]", bounds_record(0.0f, kPiF, gpu::kLobeDiffuse, false)},
        {"specular V 1.1 shift 0.08 hw 0.35",
         specular_record(view_at(1.1, 0.4), 0.08f, 0.35f, false)},
    };
    std::vector<gpu::LobeEvalRecord> records;
    for (std::size_t i = 0; i < pairs.size(); ++i)
        for (uint32_t is : {0u, 1u}) {
            gpu::LobeEvalRecord r = hashed(pairs[i].rec, 0x5150u + uint32_t(2 * i + is));
            r.importance = is;
            records.push_back(r);
        }
    const auto out = run_lobe_eval<gpu::LobeEvalOut>(ctx(), records, kSamples, false);
    for (std::size_t i = 0; i < pairs.size(); ++i)
        for (Light light : {Light::Uniform, Light::Polynomial, Light::Sky}) {
            Estimate e[2];
            double predicted[2];
            for (int is = 0; is < 2; ++is) {
                const std::size_t k = 2 * i + is;
                e[is] = estimate(&out[k * kSamples], kSamples, light);
                predicted[is] = quadrature_variance(records[k], light);
                EXPECT_NEAR(e[is].var, predicted[is], 5 * e[is].var_se)
                    << pairs[i].name << ", " << light_name(light)
                    << (is ? ", raised-triangular" : ", uniform");
            }
            const double ratio = e[1].var / e[0].var, ratio_predicted = predicted[1] / predicted[0];
            const double ratio_se =
                ratio * std::hypot(e[0].var_se / e[0].var, e[1].var_se / e[1].var);
            std::printf(
                "variance ratio raised-triangular / uniform, %-36s %-10s: measured %.4f +- %.4f, "
                "predicted %.4f\n",
                pairs[i].name.c_str(), light_name(light), ratio, ratio_se, ratio_predicted);
            RecordProperty("variance_ratio_" + std::to_string(i) + "_" + light_name(light),
                           std::to_string(ratio));
            if (ratio_predicted < 1.0 - 5 * ratio_se) {
                EXPECT_LT(ratio, 1.0) << pairs[i].name << " " << light_name(light);
            }
            if (ratio_predicted > 1.0 + 5 * ratio_se) {
                EXPECT_GT(ratio, 1.0) << pairs[i].name << " " << light_name(light);
            }
        }
}

TEST(LobeIntegralRef, QuadratureHasConverged) {
    // The reference the estimates are held to: 1.5x the nodes of both rules changes it by
    // < 1e-10 (Gauss-Legendre in theta between the kinks, the periodic trapezoid rule in phi:
    // both converge exponentially on these smooth pieces), far below the 5-sigma bounds (~1e-3).
    // One case of each kind: full sphere, a pole, a shifted and a clamped specular shell.
    const std::vector<Case> all = shell_cases();
    for (std::size_t i : {0u, 6u, 8u, 10u}) {
        const Case& c = all[i];
        const model::ConeShell s = reference_shell(c.rec);
        const model::Lobe lobe = model::Lobe(c.rec.lobe);
        for (Light light : {Light::Polynomial, Light::Sky}) {
            auto f = [&](glm::dvec3 d) {
                return model::lobe_weight(s, lobe, d) * radiance(light, d);
            };
            const std::vector<double> breaks{s.th_min, s.th_mid, s.th_max};
            const double a = sphere_band_integral(breaks, f, 48, 192),
                         b = sphere_band_integral(breaks, f, 72, 288);
            EXPECT_NEAR(a / b, 1.0, 1e-10) << c.name << " " << light_name(light);
        }
    }
}

TEST(LobeIntegralRef, FullSphereDiffuseShellIsKajiyaKayDiffuse) {
    // Weights identical over the sphere (cos(th - pi/2) = sin th), hence identical lobes.
    const model::ConeShell full = model::make_cone_shell(0.0, kPi);
    for (int i = 0; i <= 200; ++i)
        for (int k = 0; k < 8; ++k) {
            const glm::dvec3 d = model::cone_shell_direction(full, i / 200.0, k / 8.0);
            EXPECT_NEAR(model::diffuse_weight(full, d), model::kajiya_kay_diffuse_weight(d), 1e-15);
        }
    EXPECT_NEAR(model::lobe_mean_weight(full, model::Lobe::Diffuse),
                model::kajiya_kay_diffuse_mean(), 1e-15);
    // Kajiya-Kay's specular peaks on the mirror cone of the view, as the specular shell does.
    const glm::dvec3 v(std::sin(0.8), 0.0, std::cos(0.8));
    const model::ConeShell spec = model::specular_cone_shell(v, 0.0, 0.3);
    const glm::dvec3 peak(std::sin(spec.th_mid), 0.0, std::cos(spec.th_mid));
    EXPECT_NEAR(model::kajiya_kay_specular_weight(peak, v, 50.0), 1.0, 1e-12);
    EXPECT_NEAR(model::specular_weight(spec, peak), 1.0, 1e-12);
}

} // namespace
} // namespace fg::test
