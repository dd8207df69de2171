// Cone-shell sampling and weights (docs/model.md 1.2-1.4): the GLSL (shaders/lib/cone_shell.glsl,
// run through shaders/tests/lobe_eval.comp on the test device) against the double reference
// (host/model/cone_shell_ref.h), edge cases, and chi-square tests of the sampled directions.
#include "lobe_eval_runner.h"
#include "model/raised_triangular_ref.h"
#include "model/strand_samples_ref.h"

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
constexpr float kBelowOne = 0x1.fffffep-1f; // the largest float below 1
constexpr double kUlp1 = 0x1p-24;           // float's unit roundoff u (half an ulp of 1)

// Bounds the edge-case grid covers: full sphere, both poles, thin cones (exact and below the
// thin threshold), widths 1e-6 rad at the poles and the equator, out-of-range and swapped bounds.
struct Bounds {
    float th_min, th_max;
};
std::vector<Bounds> edge_bounds() {
    return {{0.0f, kPiF},
            {0.0f, 0.0f},
            {kPiF, kPiF},
            {0.7f, 0.7f},
            {1.5707964f, 1.5707964f},
            {0.0f, 1e-6f},
            {kPiF - 1e-6f, kPiF},
            {1.0f, 1.000001f},
            {1.5707f, 1.5707f + 1e-6f},
            {1e-6f, 2e-6f},
            {kPiF - 2e-6f, kPiF - 1e-6f},
            {0.4f, 0.40001f},
            {1.2f, 1.2f + 1e-7f},
            {0.0f, 1e-3f},
            {0.3f, 0.9f},
            {2.0f, kPiF},
            {0.0f, 0.2f},
            {3.0f, kPiF},
            {0.0f, 1.5707964f},
            {1.5707964f, kPiF},
            {-0.5f, 0.3f},
            {2.0f, 1.0f},
            {0.5f, 4.0f},
            {2.5f, 2.5f + 1e-6f}};
}

std::vector<float> edge_xis() {
    return {0.0f,
            0x1p-24f,
            1e-7f,
            0.25f,
            std::nextafter(0.5f, 0.0f),
            0.5f,
            std::nextafter(0.5f, 1.0f),
            0.75f,
            0.123456f,
            0.999f,
            kBelowOne};
}

std::vector<gpu::LobeEvalRecord> edge_records() {
    std::vector<gpu::LobeEvalRecord> records;
    for (Bounds b : edge_bounds())
        for (uint32_t lobe : {gpu::kLobeDiffuse, gpu::kLobeSpecular})
            for (bool is : {false, true})
                for (float x1 : edge_xis())
                    for (float x2 : edge_xis()) {
                        gpu::LobeEvalRecord r = bounds_record(b.th_min, b.th_max, lobe, is);
                        r.xi1 = x1;
                        r.xi2 = x2;
                        records.push_back(r);
                    }
    // Specular shells from views: at and near both poles, the equator, clamped on either side.
    for (double tv : {0.0, 1e-7, 0.3, kPi / 2, 2.5, kPi - 1e-7, kPi})
        for (float shift : {0.0f, 0.1f, -0.2f})
            for (float hw : {0.0f, 1e-6f, 0.2f, 0.5f, 2.0f}) {
                const glm::vec3 view(float(std::sin(tv) * std::cos(0.7)),
                                     float(std::sin(tv) * std::sin(0.7)), float(std::cos(tv)));
                for (float x1 : {0.0f, 0.5f, kBelowOne}) {
                    gpu::LobeEvalRecord r = specular_record(view * 3.0f, shift, hw, false);
                    r.xi1 = x1;
                    r.xi2 = 0.3f;
                    records.push_back(r);
                }
            }
    return records;
}

double norm(glm::dvec3 v) {
    return std::sqrt(glm::dot(v, v));
}

class ConeShellGpu : public GpuTest {};

TEST_F(ConeShellGpu, DirectionsAreUnitFiniteAndInsideTheShellOnTheEdgeCaseGrid) {
    const auto records = edge_records();
    const auto out = run_lobe_eval<gpu::LobeEvalOut>(ctx(), records, 1, false);
    double worst_unit = 0.0, worst_outside = 0.0, worst_outside_tol = 0.0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const gpu::LobeEvalOut& o = out[i];
        const model::ConeShell s = reference_shell(records[i]);
        const glm::dvec3 d(o.dir);
        for (float v : {o.dir.x, o.dir.y, o.dir.z, o.xi1, o.pdf_xi1, o.pdf, o.weight,
                        o.sample_weight, o.th_min, o.th_max, o.solid_angle, o.mean})
            ASSERT_TRUE(std::isfinite(v)) << "record " << i;
        worst_unit = std::max(worst_unit, std::abs(norm(d) - 1.0));
        // The polar angle of the float direction against the bounds of the shell the GLSL built
        // (those against the reference's are checked in MatchesTheDoubleReference...), the upper
        // both capped at pi (float(pi) lies 8.7e-8 above it).
        const double th = model::theta_of(d);
        const double lo = std::min(double(o.th_min), kPi), hi = std::min(double(o.th_max), kPi);
        const double outside = std::max({0.0, lo - th, th - hi});
        worst_outside = std::max(worst_outside, outside);
        // Angular tolerance: a float unit vector resolves angles to about 2 roundings of 1
        // (dth = z dr - r dz), and the shell's 1 - cos th and 1 + cos th at its bounds are built
        // from th_mid = (th_min + th_max) / 2, which carries one rounding of th_mid (<= u th_max;
        // h is exact by Sterbenz or carries the same): 2u (1 + th_max) in all.
        const double tol = 2 * kUlp1 * (1.0 + hi);
        worst_outside_tol = std::max(worst_outside_tol, outside / tol);
        EXPECT_LE(outside, tol) << "record " << i << " th " << th << " in [" << lo << ", " << hi
                                << "]";
        EXPECT_GE(o.weight, 0.0f);
        EXPECT_GE(o.sample_weight, 0.0f) << "record " << i << " (-1: the sampler and "
                                         << "cone_shell_sample_weight disagree)";
        EXPECT_GE(o.pdf, 0.0f);
        EXPECT_GE(o.xi1, 0.0f);
        EXPECT_LE(o.xi1, 1.0f);
        // Thin shells are deltas: every sample weight is exactly 1, Omega 0 only for th_min ==
        // th_max.
        if (s.thin) {
            EXPECT_EQ(o.sample_weight, 1.0f) << "record " << i;
            EXPECT_EQ(o.mean, 1.0f);
        }
        if (s.th_min == s.th_max) {
            EXPECT_EQ(o.solid_angle, 0.0f);
            EXPECT_EQ(o.pdf, 0.0f);
        }
    }
    // Unit length: r^2 + z^2 = 1 + (1 - z)(rounding of (1-z)+(1+z)-2), cos^2 + sin^2 = 1 within
    // 2 roundings, then 3 rounded products: 4 roundings of 1.
    EXPECT_LE(worst_unit, 4 * kUlp1);
    std::printf(
        "edge grid: %zu records, max | |d| - 1 | = %.3g (%.2f u), max outside = %.3g rad (%.2f u, "
        "%.2f of tol)\n",
        records.size(), worst_unit, worst_unit / kUlp1, worst_outside, worst_outside / kUlp1,
        worst_outside_tol);
}

TEST_F(ConeShellGpu, MatchesTheDoubleReferenceWithinFloatTolerance) {
    const auto records = edge_records();
    const auto out = run_lobe_eval<gpu::LobeEvalOut>(ctx(), records, 1, false);
    double worst_dir = 0.0, worst_w = 0.0, worst_mean = 0.0, worst_omega = 0.0, worst_bounds = 0.0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const gpu::LobeEvalRecord& r = records[i];
        const gpu::LobeEvalOut& o = out[i];
        const model::ConeShell s = reference_shell(r);
        const model::Lobe lobe = model::Lobe(r.lobe);
        // Bounds: clamping to float(pi) (GLSL) vs pi (C++) differs by 8.7e-8; the view angle of a
        // specular shell adds a few roundings of atan2: 4 roundings of pi.
        const double db = std::max(std::abs(o.th_min - s.th_min), std::abs(o.th_max - s.th_max));
        worst_bounds = std::max(worst_bounds, db);
        EXPECT_LE(db, 4 * kUlp1 * kPi) << "record " << i;
        if (s.thin != (o.th_max - o.th_min <= 2 * gpu::kConeShellThinHalfWidth))
            continue; // at the threshold
        // Direction, from the same warped xi1 (the warp is tested in raised_triangular_test.cpp):
        // the polar angle to 4 roundings (bounds, as above), the azimuth to one rounding of 2 pi f
        // (|f| <= 1/8, lobe_sincos_turns) plus the Taylor/Horner error of sin/cos (2 roundings):
        // 8 roundings of 1 per component, plus the bound difference above times |dz/dth| <= 1.
        const glm::dvec3 ref = model::cone_shell_direction(s, double(o.xi1), double(r.xi2));
        const double dd = norm(glm::dvec3(o.dir) - ref);
        worst_dir = std::max(worst_dir, dd);
        EXPECT_LE(dd, 8 * kUlp1 + db) << "record " << i;
        // Weights at the GLSL direction: cos phi by the angle-difference identity, a few
        // roundings of 1; the specular tent divides the error of phi (same budget) by h.
        const double w_ref = model::lobe_weight(s, lobe, glm::dvec3(o.dir));
        const double dw = std::abs(o.weight - w_ref);
        const double w_tol =
            8 * kUlp1 * (1.0 + (lobe == model::Lobe::Specular && !s.thin ? 1.0 / s.h : 0.0));
        worst_w = std::max(worst_w, dw / w_tol);
        EXPECT_LE(dw, w_tol) << "record " << i << " lobe " << r.lobe << " h " << s.h;
        // Means: ratios of sums of positive terms: 4 roundings, relative.
        const double dm = std::abs(o.mean / model::lobe_mean_weight(s, lobe) - 1.0);
        worst_mean = std::max(worst_mean, dm);
        EXPECT_LE(dm, 4 * kUlp1) << "record " << i;
        // Omega = 4 pi sin(th_mid) sin(h): relative 4 roundings, plus the bound difference above
        // relative to the width (clamps at pi) and to sin(th_mid) (near a pole).
        const double omega = model::solid_angle(s);
        if (omega > 0.0) {
            const double rel = std::abs(o.solid_angle / omega - 1.0);
            const double tol =
                4 * kUlp1 + 2 * db / std::max(s.h, 1e-30) + db / std::max(s.sin_mid, 1e-30);
            worst_omega = std::max(worst_omega, rel / tol);
            EXPECT_LE(rel, tol) << "record " << i;
        }
    }
    std::printf(
        "GLSL vs C++: bounds %.3g rad, direction %.3g (%.2f u), weight %.3f of tol, mean %.3g, "
        "omega %.3f of tol\n",
        worst_bounds, worst_dir, worst_dir / kUlp1, worst_w, worst_mean, worst_omega);
}

TEST(ConeShellRef, DirectionsAreUnitAndInsideTheShellOnTheEdgeCaseGrid) {
    for (Bounds b : edge_bounds()) {
        const model::ConeShell s = model::make_cone_shell(b.th_min, b.th_max);
        for (float x1 : edge_xis())
            for (float x2 : edge_xis()) {
                const glm::dvec3 d = model::cone_shell_direction(s, x1, x2);
                ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z));
                EXPECT_NEAR(norm(d), 1.0, 1e-15);
                // The literal formula loses to cancellation in 1 - z^2 near the poles: about
                // 1e-16 / sin(th) absolute, 1e-10 rad at th = 1e-6: we allow 1e-9.
                const double th = model::theta_of(d);
                EXPECT_GE(th, s.th_min - 1e-9) << b.th_min << " " << b.th_max;
                EXPECT_LE(th, s.th_max + 1e-9) << b.th_min << " " << b.th_max;
                EXPECT_GE(model::lobe_weight(s, model::Lobe::Diffuse, d), 0.0);
                EXPECT_GE(model::lobe_weight(s, model::Lobe::Specular, d), 0.0);
            }
    }
}

TEST(ConeShellRef, SpecularShellSitsOnTheMirrorConeAndClampsToTheSphere) {
    const glm::dvec3 v(std::sin(0.6) * std::cos(1.0), std::sin(0.6) * std::sin(1.0), std::cos(0.6));
    const model::ConeShell s = model::specular_cone_shell(2.0 * v, 0.0, 0.25);
    EXPECT_NEAR(s.th_mid, kPi - 0.6, 1e-14);
    EXPECT_NEAR(s.h, 0.25, 1e-14);
    // The mirror cone: directions w with w.T = -V.T (Kajiya-Kay's specular peak).
    EXPECT_NEAR(std::cos(s.th_mid), -v.z, 1e-14);
    const model::ConeShell shifted = model::specular_cone_shell(v, 0.1, 0.25);
    EXPECT_NEAR(shifted.th_mid, kPi - 0.5, 1e-14);
    // Near grazing view along the tangent: th_mid = pi - 0.1 + 0.25 would pass pi: clamped, and
    // the shell keeps its lower bound.
    const glm::dvec3 v2(std::sin(0.1), 0.0, std::cos(0.1));
    const model::ConeShell c = model::specular_cone_shell(v2, 0.0, 0.25);
    EXPECT_NEAR(c.th_min, kPi - 0.35, 1e-14);
    EXPECT_EQ(c.th_max, kPi);
    const model::ConeShell all = model::specular_cone_shell(v2, 0.0, 10.0);
    EXPECT_EQ(all.th_min, 0.0);
    EXPECT_EQ(all.th_max, kPi);
    const model::ConeShell thin = model::specular_cone_shell(v2, 0.0, 0.0);
    EXPECT_TRUE(thin.thin);
    EXPECT_EQ(model::solid_angle(thin), 0.0);
}

TEST(ConeShellRef, ClosedFormLobeIntegralsMatchQuadrature) {
    // The analytic normalizers every estimator relies on, against Gauss-Legendre in theta
    // (split at th_mid, the specular kink) with the exact azimuthal factor 2 pi: the integrands
    // are polynomials in sin/cos of theta, so 48 nodes per piece reach double rounding.
    const GaussLegendre g = gauss_legendre(48);
    for (Bounds b : std::vector<Bounds>{
             {0.0f, kPiF}, {0.0f, 0.3f}, {0.4f, 1.3f}, {2.2f, kPiF}, {1.0f, 1.0001f}})
        for (model::Lobe lobe : {model::Lobe::Diffuse, model::Lobe::Specular}) {
            const model::ConeShell s = model::make_cone_shell(b.th_min, b.th_max);
            auto f = [&](double th) {
                const glm::dvec3 w(std::sin(th), 0.0, std::cos(th));
                return 2.0 * kPi * std::sin(th) * model::lobe_weight(s, lobe, w);
            };
            const double q =
                integrate(g, s.th_min, s.th_mid, f) + integrate(g, s.th_mid, s.th_max, f);
            EXPECT_NEAR(model::lobe_integral(s, lobe) / q, 1.0, 1e-12)
                << b.th_min << " " << b.th_max;
            EXPECT_NEAR(model::lobe_mean_weight(s, lobe) * model::solid_angle(s) / q, 1.0, 1e-12);
            // Omega by the same rule.
            const double omega = integrate(g, s.th_min, s.th_max,
                                           [](double th) { return 2.0 * kPi * std::sin(th); });
            EXPECT_NEAR(model::solid_angle(s) / omega, 1.0, 1e-12);
        }
    // Full sphere: Int w_d = pi^2 (Int sin theta dw), mean pi / 4.
    const model::ConeShell full = model::make_cone_shell(0.0, kPi);
    EXPECT_NEAR(model::lobe_integral(full, model::Lobe::Diffuse), kPi * kPi, 1e-12);
    EXPECT_NEAR(model::lobe_mean_weight(full, model::Lobe::Diffuse), kPi / 4, 1e-15);
    // h -> 0: the means tend to 1 (diffuse) and 1/2 (specular tent) without cancellation.
    const model::ConeShell narrow = model::make_cone_shell(1.0, 1.0 + 1e-6);
    EXPECT_NEAR(model::lobe_mean_weight(narrow, model::Lobe::Diffuse), 1.0, 1e-12);
    EXPECT_NEAR(model::lobe_mean_weight(narrow, model::Lobe::Specular), 0.5, 1e-12);
}

// ---- chi-square ---------------------------------------------------------------------------------

struct ChiCell {
    Bounds b;
    bool importance;
};

std::vector<ChiCell> chi_cells() {
    std::vector<ChiCell> cells;
    for (Bounds b : std::vector<Bounds>{{0.0f, kPiF},
                                        {0.0f, 0.3f},
                                        {0.2f, 0.9f},
                                        {1.0f, 1.6f},
                                        {2.5f, kPiF},
                                        {kPiF - 0.05f, kPiF},
                                        {0.5f, 0.55f},
                                        {1.2f, 2.8f}})
        for (bool is : {false, true})
            cells.push_back({b, is});
    return cells;
}

constexpr int kZBins = 20, kPhiBins = 24;
constexpr uint32_t kChiSamples = 1u
                                 << 17; // 273 expected per bin at the least likely (uniform: all)

// Bins sampled directions in (u, phi), u = (cos theta - cos th_max) / (cos th_min - cos th_max)
// the position across the shell (equal-width bins in cos theta), phi the azimuth, and runs
// Pearson's test against the pdf: uniform, or raised triangular in u. Samples outside the shell
// by more than 1e-4 of its width count against the test through `outside`.
ChiSquare shell_chi_square(const model::ConeShell& s, bool expect_importance,
                           const std::vector<glm::dvec3>& dirs, int* outside) {
    std::vector<double> observed(kZBins * kPhiBins, 0.0), expected(kZBins * kPhiBins, 0.0);
    const double cos_max = std::cos(s.th_max);
    *outside = 0;
    for (const glm::dvec3& d : dirs) {
        double u = (d.z / norm(d) - cos_max) / s.dcos;
        if (u < -1e-4 || u > 1.0 + 1e-4) {
            ++*outside;
            continue;
        }
        u = std::clamp(u, 0.0, std::nextafter(1.0, 0.0));
        double phi = std::atan2(d.y, d.x);
        if (phi < 0.0)
            phi += 2.0 * kPi;
        const int iz = std::min(kZBins - 1, int(u * kZBins));
        const int ip = std::min(kPhiBins - 1, int(phi / (2.0 * kPi) * kPhiBins));
        observed[iz * kPhiBins + ip] += 1.0;
    }
    for (int iz = 0; iz < kZBins; ++iz) {
        const double a = double(iz) / kZBins, b = double(iz + 1) / kZBins;
        const double pz = expect_importance
                              ? model::raised_triangular_cdf(b) - model::raised_triangular_cdf(a)
                              : b - a;
        for (int ip = 0; ip < kPhiBins; ++ip)
            expected[iz * kPhiBins + ip] = double(dirs.size()) * pz / kPhiBins;
    }
    return chi_square(observed, expected);
}

TEST(ChiSquareHelper, IncompleteGammaMatchesClosedForms) {
    // Q(1, x) = exp(-x); Q(1/2, x) = erfc(sqrt x); Q(2, x) = (1 + x) exp(-x); both branches.
    for (double x : {0.01, 0.5, 1.0, 2.5, 10.0, 50.0}) {
        EXPECT_NEAR(gamma_q(1.0, x) / std::exp(-x), 1.0, 1e-12) << x;
        EXPECT_NEAR(gamma_q(0.5, x) / std::erfc(std::sqrt(x)), 1.0, 1e-10) << x;
        EXPECT_NEAR(gamma_q(2.0, x) / ((1.0 + x) * std::exp(-x)), 1.0, 1e-12) << x;
    }
    // Large dof: the chi-square median is near dof (1 - 2/(9 dof))^3.
    const double k = 479.0, med = k * std::pow(1.0 - 2.0 / (9.0 * k), 3.0);
    EXPECT_NEAR(gamma_q(k / 2, med / 2), 0.5, 2e-3);
    // Pooling: a bin expecting 0 that holds a sample rejects outright.
    const std::vector<double> o{10, 10, 1}, e{10.5, 10.5, 0};
    EXPECT_EQ(chi_square(o, e).p_value, 0.0);
}

TEST_F(ConeShellGpu, ChiSquareOfSampledDirectionsAgainstTheAnalyticPdf) {
    // alpha = 0.01 over the whole grid (8 shells x uniform / raised triangular), Sidak-corrected
    // per cell; a fixed seed makes the outcome deterministic, so this never flakes.
    const auto cells = chi_cells();
    std::vector<gpu::LobeEvalRecord> records;
    for (std::size_t i = 0; i < cells.size(); ++i)
        records.push_back(hashed(bounds_record(cells[i].b.th_min, cells[i].b.th_max,
                                               gpu::kLobeDiffuse, cells[i].importance),
                                 0x1234u + uint32_t(i)));
    const auto out = run_lobe_eval<glm::vec4>(ctx(), records, kChiSamples, true);
    const double alpha = sidak(0.01, int(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
        std::vector<glm::dvec3> dirs(kChiSamples);
        for (uint32_t j = 0; j < kChiSamples; ++j)
            dirs[j] = glm::dvec3(glm::vec3(out[i * kChiSamples + j]));
        const model::ConeShell s = reference_shell(records[i]);
        int outside = 0;
        const ChiSquare c = shell_chi_square(s, cells[i].importance, dirs, &outside);
        EXPECT_EQ(outside, 0);
        EXPECT_GT(c.p_value, alpha)
            << "shell [" << s.th_min << ", " << s.th_max << "] importance " << cells[i].importance
            << " chi2 " << c.statistic << " dof " << c.dof;
        std::printf("chi2 GLSL [%.3f, %.3f] %s: %.1f on %d dof, p = %.3f\n", s.th_min, s.th_max,
                    cells[i].importance ? "raised-tri" : "uniform   ", c.statistic, c.dof,
                    c.p_value);
        // The test has power: the same samples against the other sampler's pdf are rejected on
        // the wide shells (the densities differ by up to 12%).
        if (s.h > 0.3) {
            const ChiSquare wrong = shell_chi_square(s, !cells[i].importance, dirs, &outside);
            EXPECT_LT(wrong.p_value, 1e-6) << "chi-square cannot tell the samplers apart";
        }
    }
}

TEST(ConeShellRef, ChiSquareOfReferenceSampledDirections) {
    // The double reference sampler, with the reference warp and the same hash (other seeds).
    const auto cells = chi_cells();
    const double alpha = sidak(0.01, int(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const model::ConeShell s = model::make_cone_shell(cells[i].b.th_min, cells[i].b.th_max);
        const uint32_t samples = kChiSamples / 2; // half the device's batch: still >= 136 per bin
        std::vector<glm::dvec3> dirs(samples);
        for (uint32_t j = 0; j < samples; ++j) {
            const auto [x1, x2] = model::strand_hash_xi(0xbeefu + uint32_t(i), j);
            const double u = cells[i].importance ? model::raised_triangular_warp(x1) : double(x1);
            dirs[j] = model::cone_shell_direction(s, u, x2);
        }
        int outside = 0;
        const ChiSquare c = shell_chi_square(s, cells[i].importance, dirs, &outside);
        EXPECT_EQ(outside, 0);
        EXPECT_GT(c.p_value, alpha) << "shell [" << s.th_min << ", " << s.th_max << "] importance "
                                    << cells[i].importance << " chi2 " << c.statistic;
    }
}

} // namespace
} // namespace fg::test
