#include "scene/catmull_rom.h"

#include <cmath>

namespace fg::scene {
namespace {

// The centripetal knot step: sqrt of the chord length (never 0: duplicates were merged; the
// floor guards against underflow).
double knot_step(const glm::dvec3& a, const glm::dvec3& b) {
    return std::max(std::sqrt(glm::length(b - a)), 1e-300);
}

// Barry and Goldman's pyramid for the point at parameter t in [t1, t2].
glm::dvec3 evaluate(const glm::dvec3 p[4], const double k[4], double t) {
    const glm::dvec3 a1 = ((k[1] - t) * p[0] + (t - k[0]) * p[1]) / (k[1] - k[0]);
    const glm::dvec3 a2 = ((k[2] - t) * p[1] + (t - k[1]) * p[2]) / (k[2] - k[1]);
    const glm::dvec3 a3 = ((k[3] - t) * p[2] + (t - k[2]) * p[3]) / (k[3] - k[2]);
    const glm::dvec3 b1 = ((k[2] - t) * a1 + (t - k[0]) * a2) / (k[2] - k[0]);
    const glm::dvec3 b2 = ((k[3] - t) * a2 + (t - k[1]) * a3) / (k[3] - k[1]);
    return ((k[2] - t) * b1 + (t - k[1]) * b2) / (k[2] - k[1]);
}

} // namespace

void catmull_rom_refine(std::span<const glm::vec3> points, std::span<const float> radii,
                        std::size_t pieces, std::vector<glm::vec3>& out_points,
                        std::vector<float>& out_radii) {
    const std::size_t n = points.size();
    out_points.clear();
    out_radii.clear();
    if (n < 2 || pieces < 2) {
        out_points.assign(points.begin(), points.end());
        out_radii.assign(radii.begin(), radii.end());
        return;
    }
    const auto P = [&](std::size_t i) { return glm::dvec3(points[i]); };
    auto at = [&](std::ptrdiff_t i) -> glm::dvec3 {
        if (i < 0) return n >= 3 ? 3.0 * P(0) - 3.0 * P(1) + P(2) : 2.0 * P(0) - P(1);
        if (i >= static_cast<std::ptrdiff_t>(n))
            return n >= 3 ? 3.0 * P(n - 1) - 3.0 * P(n - 2) + P(n - 3) : 2.0 * P(n - 1) - P(n - 2);
        return P(static_cast<std::size_t>(i));
    };
    out_points.reserve((n - 1) * pieces + 1);
    out_radii.reserve((n - 1) * pieces + 1);
    for (std::size_t s = 0; s + 1 < n; ++s) {
        const auto i = static_cast<std::ptrdiff_t>(s);
        const glm::dvec3 p[4] = {at(i - 1), at(i), at(i + 1), at(i + 2)};
        double k[4] = {0, 0, 0, 0};
        for (int j = 1; j < 4; ++j) k[j] = k[j - 1] + knot_step(p[j - 1], p[j]);
        out_points.push_back(points[s]);
        out_radii.push_back(radii[s]);
        for (std::size_t q = 1; q < pieces; ++q) {
            const double f = static_cast<double>(q) / static_cast<double>(pieces);
            out_points.push_back(glm::vec3(evaluate(p, k, k[1] + f * (k[2] - k[1]))));
            out_radii.push_back(radii[s] + static_cast<float>(f) * (radii[s + 1] - radii[s]));
        }
    }
    out_points.push_back(points[n - 1]);
    out_radii.push_back(radii[n - 1]);
}

} // namespace fg::scene
