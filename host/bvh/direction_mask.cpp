#include "bvh/direction_mask.h"

#include "ray_cull_layout.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fg::bvh {

uint32_t direction_bin(const glm::vec3& w, uint32_t side) {
    // The same float steps as ray_cull_bin() in ray_cull.glsl. The folds use sign(x >= 0 ? 1 : -1),
    // never 0: with GLSL's sign(0) = 0 a lower-hemisphere direction with x = 0 would fold onto
    // the map's edge, far from its own cell.
    const float l1 = std::abs(w.x) + std::abs(w.y) + std::abs(w.z);
    float u = w.x / l1, v = w.y / l1;
    if (w.z < 0.0f) {
        const float fu = (1.0f - std::abs(v)) * (u >= 0.0f ? 1.0f : -1.0f);
        const float fv = (1.0f - std::abs(u)) * (v >= 0.0f ? 1.0f : -1.0f);
        u = fu;
        v = fv;
    }
    const float half = 0.5f * float(side);
    const uint32_t col = std::min(uint32_t(std::max((u + 1.0f) * half, 0.0f)), side - 1);
    const uint32_t row = std::min(uint32_t(std::max((v + 1.0f) * half, 0.0f)), side - 1);
    return row * side + col;
}

DirectionCone make_cone(const glm::dvec3& axis, double half_angle) {
    DirectionCone c;
    c.axis = glm::normalize(axis);
    c.half_angle = half_angle;
    c.sin_half = std::sin(half_angle);
    return c;
}

namespace {

glm::dvec3 octahedral_decode(double u, double v) {
    const double z = 1.0 - std::abs(u) - std::abs(v);
    glm::dvec3 d(u, v, z);
    if (z < 0.0) {
        d.x = (1.0 - std::abs(v)) * (u >= 0.0 ? 1.0 : -1.0);
        d.y = (1.0 - std::abs(u)) * (v >= 0.0 ? 1.0 : -1.0);
    }
    return glm::normalize(d);
}

} // namespace

DirectionCone cell_cone(uint32_t side, uint32_t col, uint32_t row) {
    // Within a quadrant of the map, each side of the fold |u| + |v| = 1 decodes linearly, so the
    // cell's directions are the radial projections of (at most two) planar convex polygons whose
    // corners are the cell's corners and the fold's crossings of its edges: the spherical convex
    // hull of those corners. A cap (< a hemisphere) holding the corners holds the hull.
    const double w = 2.0 / double(side);
    const double u0 = -1.0 + w * col, u1 = u0 + w, v0 = -1.0 + w * row, v1 = v0 + w;
    const double su = u0 + u1 > 0.0 ? 1.0 : -1.0, sv = v0 + v1 > 0.0 ? 1.0 : -1.0;
    std::vector<glm::dvec2> corners = {{u0, v0}, {u1, v0}, {u0, v1}, {u1, v1}};
    for (double u : {u0, u1}) { // fold: su u + sv v = 1
        const double v = sv * (1.0 - su * u);
        if (v >= v0 && v <= v1) corners.emplace_back(u, v);
    }
    for (double v : {v0, v1}) {
        const double u = su * (1.0 - sv * v);
        if (u >= u0 && u <= u1) corners.emplace_back(u, v);
    }
    glm::dvec3 sum(0.0);
    std::vector<glm::dvec3> dirs;
    for (const glm::dvec2& c : corners) {
        dirs.push_back(octahedral_decode(c.x, c.y));
        sum += dirs.back();
    }
    const glm::dvec3 axis = glm::normalize(sum);
    double half = 0.0;
    for (const glm::dvec3& d : dirs) half = std::max(half, std::acos(std::clamp(glm::dot(axis, d), -1.0, 1.0)));
    return make_cone(axis, half + kDirectionMargin);
}


SkinSupport::SkinSupport(const scene::Mesh& mesh, uint32_t side) {
    double scale = 0.0;
    for (const glm::vec3& p : mesh.positions)
        scale = std::max({scale, double(std::abs(p.x)), double(std::abs(p.y)), double(std::abs(p.z))});
    // Rays start at least this far above a plane they leave: far above the watertight test's
    // float error (a few ulps of the coordinates), so its t cannot round to the wrong sign;
    // and above the float rounding of the plane test itself (< 2e-6 of the scale).
    margin_ = 2e-5 * scale + 1e-7;
    std::vector<DirectionCone> bins;
    for (uint32_t row = 0; row < gpu::kRayCullSide; ++row)
        for (uint32_t col = 0; col < gpu::kRayCullSide; ++col)
            bins.push_back(cell_cone(gpu::kRayCullSide, col, row));
    const double w = 2.0 / side;
    for (uint32_t row = 0; row < side; ++row)
        for (uint32_t col = 0; col < side; ++col) {
            const glm::dvec3 m = octahedral_decode(-1.0 + w * (col + 0.5), -1.0 + w * (row + 0.5));
            const glm::vec3 mf(m); // the plane the float test uses
            double h = -std::numeric_limits<double>::infinity();
            for (const glm::vec3& p : mesh.positions) h = std::max(h, glm::dot(glm::dvec3(p), glm::dvec3(mf)));
            if (!std::isfinite(h)) continue; // no skin, or a non-finite vertex: no plane
            DirectionMask clear{};
            for (uint32_t b = 0; b < bins.size(); ++b) { // the bin's cone within dot(w, m) > 0
                const double c = glm::dot(bins[b].axis, glm::dvec3(mf)) / glm::length(glm::dvec3(mf));
                if (c > bins[b].sin_half + 1e-9) clear[b >> 5] |= 1u << (b & 31u);
            }
            mx_.push_back(mf.x);
            my_.push_back(mf.y);
            mz_.push_back(mf.z);
            ml1_.push_back(std::nextafter(std::abs(mf.x) + std::abs(mf.y) + std::abs(mf.z), 1e30f));
            support_.push_back(std::nextafter(float(h), std::numeric_limits<float>::infinity()));
            clears_.push_back(clear);
        }
}

DirectionMask SkinSupport::mask(const OriginHull& origins) const {
    DirectionMask clear{};
    if (origins.points.empty()) return DirectionMask{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu,
                                                     0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu};
    double extent = 0.0;
    for (const glm::dvec3& p : origins.points)
        extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    // Float points err by half an ulp of the extent: inside the margin's 2e-6 share.
    const float margin = float(margin_ + 2e-5 * extent);
    const float grow = float(origins.grow * (1.0 + 1e-6));
    const std::size_t n = support_.size();
    thread_local std::vector<float> lowest;
    lowest.assign(n, std::numeric_limits<float>::infinity());
    for (const glm::dvec3& pd : origins.points) {
        const glm::vec3 p(pd);
        for (std::size_t k = 0; k < n; ++k)
            lowest[k] = std::min(lowest[k], p.x * mx_[k] + p.y * my_[k] + p.z * mz_[k]);
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (!(lowest[k] - grow * ml1_[k] - support_[k] > margin)) continue;
        for (std::size_t i = 0; i < clear.size(); ++i) clear[i] |= clears_[k][i];
    }
    DirectionMask m;
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = ~clear[i];
    return m;
}

} // namespace fg::bvh
