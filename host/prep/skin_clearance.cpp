#include "prep/skin_clearance.h"

#include "bvh/closest_point.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numbers>

namespace fg::scene {

SkinPlanes skin_planes(const Mesh& skin) {
    SkinPlanes out;
    out.planes.assign(skin.triangles.size(), SkinPlane{});
    // cos(kAngleLimit - tilt), at most 90 degrees apart (h >= 0 is required anyway); 2: never.
    auto least_ratio = [](double tilt) {
        const double room = kAngleLimit * std::numbers::pi / 180.0 - tilt;
        return room < 0 ? 2.0 : room >= std::numbers::pi / 2 ? 0.0 : std::cos(room);
    };
    const bool shading = skin.normals.size() == skin.positions.size();
    for (std::size_t i = 0; i < skin.triangles.size(); ++i) {
        SkinPlane& pl = out.planes[i];
        const glm::uvec3 t = skin.triangles[i];
        const glm::dvec3 p0 = skin.positions[t.x], p1 = skin.positions[t.y], p2 = skin.positions[t.z];
        const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
        const double len = glm::length(c);
        if (!(len > 0) || !std::isfinite(len)) continue;
        glm::dvec3 n = c / len;
        double least_cos = 1; // of the angle between n and a shading normal
        if (shading) {
            // Either side of the plane: the fit reads the shading normals, not the winding. Each
            // normal long enough that their blend never falls back to the winding's normal
            // (skin_direction_at: under 1e-12 squared).
            const glm::dvec3 sum = glm::dvec3(skin.normals[t.x]) + glm::dvec3(skin.normals[t.y]) +
                                   glm::dvec3(skin.normals[t.z]);
            if (glm::dot(sum, n) < 0) n = -n;
            for (uint32_t v : {t.x, t.y, t.z}) {
                const glm::dvec3 nv = skin.normals[v];
                const double l = glm::length(nv);
                least_cos = l * l > 1e-10 ? std::min(least_cos, glm::dot(nv, n) / l) : -1.0;
            }
        }
        pl.normal = n;
        pl.offset = glm::dot(n, p0);
        // The normals' cone must stay convex, and their blend far from zero (the fallback), so
        // a tilt over 75 degrees (or a normal too short) rules the triangle out.
        if (least_cos < std::cos(kMaxTilt * std::numbers::pi / 180.0)) continue;
        const double tilt = std::acos(std::min(1.0, least_cos));
        pl.least_ratio = least_ratio(tilt);
        pl.min_height = kHeightUlps * FLT_EPSILON * std::max({max_abs(p0), max_abs(p1), max_abs(p2)});
    }
    return out;
}

namespace {

// As bvh::closest_point computes it (so the same bits).
float squared_distance(const Mesh& skin, uint32_t triangle, glm::vec3 p) {
    glm::vec3 q, bary;
    return bvh::squared_distance_to_triangle(skin, triangle, p, q, bary);
}

// The proof for up to 64 points at once: `pts` with the squared radius within which the
// query's answer for each lies. The traversal carries the set of points whose ball meets the
// node's box (a child's box lies in its parent's).
bool points_clear_skin(std::span<const glm::vec3> pts, std::span<const float> bound,
                       std::span<const double> radius, std::span<const float> point_ulps,
                       const Mesh& skin, const bvh::Bvh& skin_bvh,
                       const SkinPlanes& planes) {
    using Mask = uint64_t;
    // The box of every point's ball: a node's box that holds it meets every ball (no test per
    // point; rare: the fur reaches out of the skin's boxes), one apart from it meets none.
    bvh::Aabb reach;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const float r = std::sqrt(bound[i]) * (1.0f + 0x1p-9f);
        reach.grow(pts[i] - r);
        reach.grow(pts[i] + r);
    }
    auto near = [&](const bvh::Aabb& box, Mask in) {
        if (glm::any(glm::greaterThan(box.lo, reach.hi)) || glm::any(glm::lessThan(box.hi, reach.lo))) return Mask(0);
        if (glm::all(glm::lessThanEqual(box.lo, reach.lo)) && glm::all(glm::greaterThanEqual(box.hi, reach.hi)))
            return in;
        Mask out = 0;
        for (; in; in &= in - 1) {
            const int i = std::countr_zero(in);
            if (bvh::distance_squared(box, pts[i]) < bound[i]) out |= Mask(1) << i;
        }
        return out;
    };
    // Every triangle the query could return for one of the points passes the lemma for it, or
    // is farther from it than its bound.
    auto triangle_clears = [&](uint32_t tri, Mask points) {
        const SkinPlane& pl = planes.planes[tri];
        for (; points; points &= points - 1) {
            const int i = std::countr_zero(points);
            // Heights and rounding in ulps of the triangle's coordinates and of the point's.
            const double h = glm::dot(pl.normal, glm::dvec3(pts[i])) - pl.offset;
            const double least_h = std::max(pl.min_height, double(point_ulps[i]));
            if (h >= least_h &&
                (pl.least_ratio == 0 ||
                 h >= pl.least_ratio * (radius[i] + least_h * (kRoundingUlps / kHeightUlps))))
                continue;
            if (squared_distance(skin, tri, pts[i]) <= bound[i]) return false;
        }
        return true;
    };
    struct Entry {
        uint32_t node;
        Mask points; // those near the parent's box
    };
    Entry stack[2 * 64 + 2];
    int sp = 0;
    stack[sp++] = {0, pts.size() == 64 ? ~Mask(0) : (Mask(1) << pts.size()) - 1};
    while (sp > 0) {
        const Entry e = stack[--sp];
        const bvh::Node& node = skin_bvh.nodes[e.node];
        const Mask points = near(node.box, e.points);
        if (!points) continue;
        if (node.leaf()) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i)
                if (!triangle_clears(skin_bvh.prims[i], points)) return false;
            continue;
        }
        stack[sp++] = {node.first, points};
        stack[sp++] = {node.first + 1, points};
    }
    return true;
}

} // namespace

bool strand_clears_skin(std::span<const glm::dvec3> points, uint32_t near_triangle, const Mesh& skin,
                        const bvh::Bvh& skin_bvh, const SkinPlanes& planes) {
    if (points.size() < 2) return true;
    if (skin_bvh.empty() || near_triangle >= skin.triangles.size()) return false;
    thread_local std::vector<glm::vec3> pts;
    thread_local std::vector<float> bound, ulps;
    thread_local std::vector<double> radius;
    pts.clear();
    bound.clear();
    ulps.clear();
    radius.clear();
    for (std::size_t i = 1; i < points.size(); ++i) {
        const glm::vec3 p(points[i]);
        const float b = squared_distance(skin, near_triangle, p) * (1.0f + 0x1p-9f) + FLT_MIN;
        if (!(b < std::numeric_limits<float>::infinity()) || !std::isfinite(p.x + p.y + p.z)) return false;
        pts.push_back(p);
        bound.push_back(b);
        ulps.push_back(kHeightUlps * FLT_EPSILON * std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}));
        radius.push_back(std::sqrt(double(b)) * (1.0 + 0x1p-9));
    }
    for (std::size_t first = 0; first < pts.size(); first += 64) {
        const std::size_t n = std::min<std::size_t>(64, pts.size() - first);
        if (!points_clear_skin(std::span(pts).subspan(first, n), std::span(bound).subspan(first, n),
                               std::span(radius).subspan(first, n), std::span(ulps).subspan(first, n), skin,
                               skin_bvh, planes))
            return false;
    }
    return true;
}

} // namespace fg::scene
