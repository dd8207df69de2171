#include "model/frame_ref.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace fg::model {
namespace {

constexpr double kDegenerate = 0x1p-40; // relative segment length below which a point repeats

std::optional<glm::dvec3> segment_direction(glm::dvec3 p0, glm::dvec3 p1) {
    const glm::dvec3 d = p1 - p0;
    const double m = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    const glm::dvec3 a = glm::max(glm::abs(p0), glm::abs(p1));
    const double scale = std::max({a.x, a.y, a.z});
    if (!(m > kDegenerate * scale) || m == 0.0)
        return std::nullopt;
    const glm::dvec3 e = d / m;
    return e / glm::length(e);
}

glm::dvec3 project_x(glm::dvec3 t, glm::dvec3 x0) {
    const glm::dvec3 x = x0 - glm::dot(x0, t) * t;
    const double l2 = glm::dot(x, x);
    if (!(l2 > 1e-20 * glm::dot(x0, x0)) || l2 == 0.0)
        return orthonormal_basis_vector(t);
    return x / std::sqrt(l2);
}

glm::dvec3 fallback_tangent(glm::dvec3 x0) {
    const double l = glm::length(x0);
    return l > 0.0 ? orthonormal_basis_vector(x0 / l) : glm::dvec3(0.0, 0.0, 1.0);
}

} // namespace

glm::dvec3 orthonormal_basis_vector(glm::dvec3 n) {
    const double sgn = n.z >= 0.0 ? 1.0 : -1.0;
    const double a = -1.0 / (sgn + n.z);
    const double b = n.x * n.y * a;
    return {1.0 + sgn * n.x * n.x * a, sgn * b, -sgn * n.x};
}

std::vector<glm::dvec3> polyline_tangents(std::span<const glm::dvec3> points, glm::dvec3 x0) {
    const std::size_t m = points.size();
    std::vector<std::optional<glm::dvec3>> seg(m > 0 ? m - 1 : 0);
    for (std::size_t j = 0; j + 1 < m; ++j)
        seg[j] = segment_direction(points[j], points[j + 1]);
    std::vector<glm::dvec3> t(m);
    std::optional<glm::dvec3> d_in; // last non-degenerate segment ending at or before i
    const glm::dvec3 fallback = fallback_tangent(x0);
    std::size_t next = 0; // first non-degenerate segment starting at or after i
    for (std::size_t i = 0; i < m; ++i) {
        if (i > 0 && seg[i - 1])
            d_in = seg[i - 1];
        next = std::max(next, i);
        while (next + 1 < m && !seg[next])
            ++next;
        const std::optional<glm::dvec3> d_out =
            (next + 1 < m && seg[next]) ? seg[next] : std::optional<glm::dvec3>{};
        if (d_in && d_out) {
            const glm::dvec3 s = *d_in + *d_out;
            const double l2 = glm::dot(s, s);
            t[i] = l2 > 1e-24 ? s / std::sqrt(l2) : *d_in;
        } else if (d_in) {
            t[i] = *d_in;
        } else if (d_out) {
            t[i] = *d_out;
        } else {
            t[i] = fallback;
        }
    }
    return t;
}

std::vector<Frame> rotation_minimizing_frames(std::span<const glm::dvec3> points, glm::dvec3 x0) {
    const std::vector<glm::dvec3> t = polyline_tangents(points, x0);
    std::vector<Frame> frames(points.size());
    if (points.empty())
        return frames;
    frames[0].t = t[0];
    frames[0].x = project_x(t[0], x0);
    frames[0].y = glm::cross(t[0], frames[0].x);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const Frame& f = frames[i];
        // Reflection 1 in the plane bisecting the chord (normal to t for a repeated point: the
        // limit of a short chord along t), reflection 2 in the plane bisecting t1 and tL.
        const glm::dvec3 v1 = segment_direction(points[i], points[i + 1]).value_or(f.t);
        glm::dvec3 x = f.x - 2.0 * glm::dot(v1, f.x) * v1;
        const glm::dvec3 tl = f.t - 2.0 * glm::dot(v1, f.t) * v1;
        const glm::dvec3 t1 = t[i + 1];
        const glm::dvec3 v2 = t1 - tl;
        const double c2 = glm::dot(v2, v2);
        if (c2 > 1e-24)
            x -= (2.0 / c2) * glm::dot(v2, x) * v2;
        else
            x = f.x; // both tangents orthogonal to the chord: no continuous choice; carry
        Frame& g = frames[i + 1];
        g.t = t1;
        g.x = project_x(t1, x);
        g.y = glm::cross(t1, g.x);
    }
    return frames;
}

} // namespace fg::model
