#pragma once
// Helpers of the lobe library's tests (tests/model/*_test.cpp): running a two-buffer test
// program, Gauss-Legendre quadrature, the chi-square test with its incomplete gamma function,
// and the analytic radiance fields the lobe integrals are checked under.
#include "gpu.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"
#include "vk/pipeline.h"
#include "vk/spirv_registry.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <string>
#include <vector>

namespace fg::test::lobes {

// Runs `program` over `invocations` threads with one storage buffer of inputs and one of
// outputs (filled with 0xff bytes first, so a slot the program skipped reads as NaN / ~0u).
template <class Out, class In, class Push>
std::vector<Out> run_program(vk::Context& c, const char* program, uint32_t in_binding,
                             uint32_t out_binding, std::span<const In> in, std::size_t out_count,
                             const Push& push, uint64_t invocations, uint32_t group_size) {
    vk::Buffer input(c, std::max<std::size_t>(in.size_bytes(), 16),
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device,
                     std::string(program) + " in");
    vk::Buffer output(c, std::max<std::size_t>(out_count * sizeof(Out), 16),
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      vk::MemoryUse::Device, std::string(program) + " out");
    if (!in.empty())
        input.upload(in);
    vk::ComputePipeline pipeline(c, {program,
                                     spirv_test::find(program),
                                     {{in_binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                                      {out_binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                                     {},
                                     sizeof(Push)});
    vk::DescriptorSet set(c, pipeline);
    set.bind(in_binding, input).bind(out_binding, output);
    vk::CommandBatch batch(c, program);
    batch.fill(output, 0xffffffffu);
    batch.dispatch(set, push, vk::group_count(invocations, group_size));
    batch.submit_and_wait();
    std::vector<Out> out(out_count);
    output.download(out.data(), out_count * sizeof(Out));
    return out;
}

// ---- quadrature ---------------------------------------------------------------------------------

struct GaussLegendre {
    std::vector<double> x, w; // nodes and weights on [-1, 1]
};

// n-point Gauss-Legendre rule: Newton on P_n from the Chebyshev-like guess, P_n by recurrence.
inline GaussLegendre gauss_legendre(int n) {
    GaussLegendre g;
    g.x.resize(n);
    g.w.resize(n);
    for (int i = 0; i < n; ++i) {
        double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1.0, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            const double dx = p1 / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16)
                break;
        }
        g.x[i] = x;
        g.w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
    return g;
}

// Int_a^b f(x) dx with rule g.
template <class F> double integrate(const GaussLegendre& g, double a, double b, F&& f) {
    const double m = 0.5 * (a + b), h = 0.5 * (b - a);
    double s = 0.0;
    for (std::size_t i = 0; i < g.x.size(); ++i)
        s += g.w[i] * f(m + h * g.x[i]);
    return s * h;
}

// Int over the directions with theta in [th0, th1] of f(w) dw: Gauss-Legendre in theta on each
// piece between consecutive `breaks` (where f has kinks), the periodic trapezoid rule in the
// azimuth (spectrally accurate for smooth periodic integrands).
template <class F>
double sphere_band_integral(std::vector<double> breaks, F&& f, int n_theta = 48, int n_phi = 192) {
    const GaussLegendre g = gauss_legendre(n_theta);
    std::sort(breaks.begin(), breaks.end());
    double total = 0.0;
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
        if (breaks[b + 1] <= breaks[b])
            continue;
        total += integrate(g, breaks[b], breaks[b + 1], [&](double th) {
            const double st = std::sin(th), ct = std::cos(th);
            double ring = 0.0;
            for (int k = 0; k < n_phi; ++k) {
                const double ph = 2.0 * std::numbers::pi * (k + 0.5) / n_phi;
                ring += f(glm::dvec3(st * std::cos(ph), st * std::sin(ph), ct));
            }
            return ring * (2.0 * std::numbers::pi / n_phi) * st;
        });
    }
    return total;
}

// ---- chi-square ---------------------------------------------------------------------------------

// Regularized upper incomplete gamma Q(a, x) = Gamma(a, x) / Gamma(a), a > 0, x >= 0: the series
// of P = 1 - Q for x < a + 1, else the continued fraction of Q by modified Lentz; both converge
// to 1e-15 relative here (Numerical Recipes 6.2 describes the method).
inline double gamma_q(double a, double x) {
    if (x <= 0.0)
        return 1.0;
    const double log_pre = a * std::log(x) - x - std::lgamma(a);
    if (x < a + 1.0) {
        double term = 1.0 / a, sum = term;
        for (int n = 1; n < 100000; ++n) {
            term *= x / (a + n);
            sum += term;
            if (std::abs(term) < std::abs(sum) * 1e-16)
                break;
        }
        return std::max(0.0, 1.0 - sum * std::exp(log_pre));
    }
    const double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 100000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny)
            d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny)
            c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-16)
            break;
    }
    return std::exp(log_pre) * h;
}

struct ChiSquare {
    double statistic = 0.0;
    int dof = 0;
    double p_value = 1.0;
    int bins = 0; // after merging
};

// Pearson's chi-square of observed counts against expected counts (same total). Bins expected
// to hold fewer than 5 are pooled (smallest first) until every pooled bin expects 5 or more; a
// sample in a bin of expected count 0 gives p = 0.
inline ChiSquare chi_square(std::span<const double> observed, std::span<const double> expected) {
    std::vector<std::size_t> order(observed.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return expected[a] < expected[b]; });
    ChiSquare r;
    double pool_o = 0.0, pool_e = 0.0;
    for (std::size_t i : order) {
        if (expected[i] <= 0.0 && observed[i] > 0.0) {
            r.p_value = 0.0;
            r.statistic = INFINITY;
            return r;
        }
        if (expected[i] < 5.0 || pool_e > 0.0) {
            pool_o += observed[i];
            pool_e += expected[i];
            if (pool_e >= 5.0) {
                r.statistic += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
                ++r.bins;
                pool_o = pool_e = 0.0;
            }
            continue;
        }
        r.statistic += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
        ++r.bins;
    }
    if (pool_e > 0.0) { // a remainder below 5: fold it into the statistic as one more bin
        r.statistic += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        ++r.bins;
    }
    r.dof = r.bins - 1;
    r.p_value = r.dof > 0 ? gamma_q(0.5 * r.dof, 0.5 * r.statistic) : 1.0;
    return r;
}

// Per-test significance for an overall `alpha` over `tests` independent tests (Sidak).
inline double sidak(double alpha, int tests) {
    return 1.0 - std::pow(1.0 - alpha, 1.0 / tests);
}

// ---- radiance fields, in the hair frame ---------------------------------------------------------

enum class Light { Uniform, Polynomial, Sky };
inline const char* light_name(Light l) {
    return l == Light::Uniform ? "uniform" : l == Light::Polynomial ? "polynomial" : "sky";
}

inline double radiance(Light l, glm::dvec3 w) {
    switch (l) {
    case Light::Uniform:
        return 1.0;
    case Light::Polynomial:
        return 1.0 + 0.8 * w.z + 0.5 * w.x * w.x;
    case Light::Sky: {
        // A bright smooth sky gradient plus a sun-like peak (width about 0.3 rad).
        const glm::dvec3 up = glm::normalize(glm::dvec3(0.3, -0.4, 0.87));
        const glm::dvec3 sun = glm::normalize(glm::dvec3(0.7, 0.2, -0.5));
        const double g = 0.5 + 0.5 * glm::dot(w, up);
        return 0.2 + 0.6 * g * g + 2.0 * std::exp(10.0 * (glm::dot(w, sun) - 1.0));
    }
    }
    return 0.0;
}

} // namespace fg::test::lobes
