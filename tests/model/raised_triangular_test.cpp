// Raised-triangular importance sampling (docs/model.md 1.4) in C++ double and in GLSL, plus the
// library's device-independent trig (shaders/lib/cone_shell.glsl) that every bound and weight
// goes through.
#include "lobe_test_layout.h"
#include "lobe_test_util.h"
#include "model/raised_triangular_ref.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace fg::test {
namespace {

using namespace fg::test::lobes;

constexpr float kBelowOne = 0x1.fffffep-1f;

TEST(RaisedTriangularRef, InverseCdfIsMonotoneContinuousAndMapsTheUnitIntervalOntoItself) {
    EXPECT_EQ(model::raised_triangular_warp(0.0), 0.0);
    EXPECT_NEAR(model::raised_triangular_warp(1.0), 1.0, 1e-15);
    // Continuity at 1/2: both branches give 1/2 there (sqrt(6.25) = 2.5), and the one-sided
    // limits agree to the slope (1/p(1/2) = 0.9) times the step.
    EXPECT_NEAR(model::raised_triangular_warp(0.5), 0.5, 1e-15);
    const double below = std::nextafter(0.5, 0.0), above = std::nextafter(0.5, 1.0);
    EXPECT_NEAR(model::raised_triangular_warp(above) - model::raised_triangular_warp(below),
                0.9 * (above - below), 1e-15);
    double prev = -1.0;
    const int n = 1 << 20;
    for (int i = 0; i <= n; ++i) {
        const double xi = double(i) / n;
        const double x = model::raised_triangular_warp(xi);
        ASSERT_GE(x, prev) << xi;
        ASSERT_GE(x, 0.0);
        ASSERT_LE(x, 1.0);
        // It inverts the CDF: F(warp(xi)) = xi (double rounding of a few sqrt and products).
        ASSERT_NEAR(model::raised_triangular_cdf(x), xi, 1e-14) << xi;
        prev = x;
    }
}

TEST(RaisedTriangularRef, PdfIntegratesToOneAndIsTheDerivativeOfTheCdf) {
    // p is linear on each half: 2-point Gauss-Legendre per half is exact, 8 points checks it.
    const GaussLegendre g = gauss_legendre(8);
    const double total = integrate(g, 0.0, 0.5, model::raised_triangular_pdf) +
                         integrate(g, 0.5, 1.0, model::raised_triangular_pdf);
    EXPECT_NEAR(total, 1.0, 1e-14);
    EXPECT_NEAR(model::raised_triangular_pdf(0.0), 8.0 / 9.0, 1e-15);
    EXPECT_NEAR(model::raised_triangular_pdf(0.5), 10.0 / 9.0, 1e-15);
    EXPECT_EQ(model::raised_triangular_pdf(-0.1), 0.0);
    EXPECT_EQ(model::raised_triangular_pdf(1.1), 0.0);
    for (int i = 1; i < 100; ++i) {
        const double x = i / 100.0, e = 1e-6;
        const double dcdf =
            (model::raised_triangular_cdf(x + e) - model::raised_triangular_cdf(x - e)) / (2 * e);
        // Central difference of a piecewise quadratic: exact but for rounding (1e-16 / 1e-6);
        // at the kink x = 1/2 it is off by |p'| e / 2 = 2.2e-7.
        EXPECT_NEAR(dcdf, model::raised_triangular_pdf(x), i == 50 ? 2.3e-7 : 1e-9) << x;
    }
}

class LobeMathGpu : public GpuTest {
  protected:
    std::vector<gpu::LobeMathOut> run(const std::vector<glm::vec2>& in) {
        const gpu::LobeMathPush push{uint32_t(in.size())};
        return run_program<gpu::LobeMathOut, glm::vec2>(
            ctx(), "test_lobe_math_eval", gpu::kLobeMathBindingInput, gpu::kLobeMathBindingOutput,
            std::span<const glm::vec2>(in), in.size(), push, in.size(), gpu::kLobeMathGroupSize);
    }
};

TEST_F(LobeMathGpu, RaisedTriangularWarpIsMonotoneContinuousInRangeAndMatchesTheReference) {
    // Every multiple of 2^-18, plus the 4096 floats on either side of 0, 1/2 and 1 (where the
    // branches meet and where sqrt's argument is a perfect square).
    std::vector<glm::vec2> in;
    for (int i = 0; i <= (1 << 18); ++i)
        in.push_back({float(i) * 0x1p-18f, 0.0f});
    for (float c : {0.0f, 0.5f, 1.0f}) {
        float lo = c, hi = c;
        for (int i = 0; i < 4096; ++i) {
            lo = std::nextafter(lo, -1.0f);
            hi = std::nextafter(hi, 2.0f);
            if (lo >= 0.0f)
                in.push_back({lo, 0.0f});
            if (hi <= 1.0f)
                in.push_back({hi, 0.0f});
        }
    }
    in.push_back({kBelowOne, 0.0f});
    std::sort(in.begin(), in.end(), [](glm::vec2 a, glm::vec2 b) { return a.x < b.x; });
    const auto out = run(in);
    float prev = -1.0f;
    double max_err = 0.0, max_pdf_err = 0.0, max_cdf_err = 0.0;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const float xi = in[i].x, x = out[i].warp;
        ASSERT_FALSE(std::isnan(x)) << xi;
        ASSERT_GE(x, prev) << "not monotone at xi = " << xi;
        ASSERT_GE(x, 0.0f);
        ASSERT_LE(x, 1.0f);
        prev = x;
        max_err = std::max(max_err, std::abs(double(x) - model::raised_triangular_warp(xi)));
        max_pdf_err =
            std::max(max_pdf_err, std::abs(out[i].pdf - model::raised_triangular_pdf(xi)));
        max_cdf_err =
            std::max(max_cdf_err, std::abs(out[i].cdf - model::raised_triangular_cdf(xi)));
    }
    // Error budget of the float warp (raised_triangular.glsl): the roundings of 4.5 xi and of
    // the sum (< 4.8e-7 on numbers below 8) pass through sqrt's derivative (< 1/4), plus half an
    // ulp of the sqrt (1.2e-7): < 3e-7 < 2^-21.
    EXPECT_LE(max_err, 0x1p-21) << "warp error";
    // pdf and cdf: a handful of roundings of numbers of order 1.
    EXPECT_LE(max_pdf_err, 4 * 0x1p-24);
    EXPECT_LE(max_cdf_err, 4 * 0x1p-24);
    EXPECT_EQ(out.front().warp, 0.0f); // xi = 0
    // Continuity at 1/2: exactly 1/2 there, and the neighbours within the slope (0.9) times one
    // float step plus the error budget above.
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i].x != 0.5f)
            continue;
        EXPECT_EQ(out[i].warp, 0.5f);
        EXPECT_NEAR(out[i - 1].warp, 0.5f, 0x1p-21);
        EXPECT_NEAR(out[i + 1].warp, 0.5f, 0x1p-21);
    }
    std::printf(
        "raised triangular GLSL: max |warp - ref| %.3g, pdf %.3g, cdf %.3g over %zu inputs\n",
        max_err, max_pdf_err, max_cdf_err, in.size());
}

TEST_F(LobeMathGpu, DeviceIndependentTrigIsAccurateToAFewUlps) {
    std::vector<glm::vec2> in;
    // Angles over [-2 pi, 2 pi] (radians for sincos, turns of [-2, 2] for sincos_turns), the
    // tiny half-widths the shells need, exact pi and pi/2 in float, and atan2 over all octants.
    for (int i = -20000; i <= 20000; ++i)
        in.push_back({float(i) * 3.1415927f / 10000.0f, 0.0f});
    for (float t = 1e-12f; t < 1.0f; t *= 1.37f)
        in.push_back({t, 0.0f});
    in.push_back({std::numbers::pi_v<float>, 0.0f});
    in.push_back({std::numbers::pi_v<float> / 2, 0.0f});
    const std::size_t trig_count = in.size();
    for (int i = 0; i < 4000; ++i) {
        const double a = std::numbers::pi * i / 3999.0;
        in.push_back({float(std::cos(a)), float(std::sin(a))});
        in.push_back({float(std::cos(a) * 1e-20), float(std::sin(a) * 1e-20)});
    }
    in.push_back({0.0f, 0.0f});
    const auto out = run(in);
    double sin_err = 0, cos_err = 0, rel_small = 0, turns_err = 0, atan_err = 0;
    for (std::size_t i = 0; i < trig_count; ++i) {
        const double a = in[i].x;
        sin_err = std::max(sin_err, std::abs(out[i].sin_a - std::sin(a)));
        cos_err = std::max(cos_err, std::abs(out[i].cos_a - std::cos(a)));
        if (std::abs(a) < 0.5)
            rel_small = std::max(rel_small, std::abs(out[i].sin_a / std::sin(a) - 1.0));
        if (std::abs(a) <= 2.0) {
            const double t = 2.0 * std::numbers::pi * a;
            turns_err = std::max({turns_err, std::abs(out[i].sin_turns - std::sin(t)),
                                  std::abs(out[i].cos_turns - std::cos(t))});
        }
    }
    for (std::size_t i = trig_count; i < in.size(); ++i) {
        const double ref = std::atan2(double(in[i].y), double(in[i].x));
        if (ref == 0.0) {
            EXPECT_EQ(out[i].atan2_ba, 0.0f);
        } else {
            atan_err = std::max(atan_err, std::abs(out[i].atan2_ba - ref) / ref);
        }
    }
    std::printf("lobe trig: |sin err| %.3g |cos err| %.3g, rel sin err (|x|<0.5) %.3g, turns %.3g, "
                "atan2 rel %.3g\n",
                sin_err, cos_err, rel_small, turns_err, atan_err);
    // Absolute error over |x| <= 2 pi: reduction exact to ~1e-15, Taylor truncation < 2e-9,
    // Horner rounding ~1 ulp of a result below 1: we allow 2 ulps of 1 (2^-23).
    EXPECT_LE(sin_err, 0x1p-23);
    EXPECT_LE(cos_err, 0x1p-23);
    // Relative accuracy of small sines (what keeps 1e-6 rad shells exact): 2 ulps.
    EXPECT_LE(rel_small, 0x1p-22);
    // Turns: t - k/4 exact, then one rounding of 2 pi f (|2 pi f| <= pi/4): 2 ulps of 1 again, but
    // the input itself is a float multiple of pi/10000 in turns, so the reference sees the same t.
    EXPECT_LE(turns_err, 0x1p-23);
    // atan2: relative, a few roundings (division, reduction, Horner): 4 ulps.
    EXPECT_LE(atan_err, 0x1p-21);
}

} // namespace
} // namespace fg::test
