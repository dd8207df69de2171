#include "prep/skin_clearance.h"

#include "bvh/closest_point.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>

namespace fg::scene {

namespace {

// Node i's cone and those of its subtree, bottom up: the axis along the sum of its triangles'
// normals; the spread (radians, into `spread`) each triangle's angle from it at a leaf, else the
// largest of a child's spread plus the angle between the axes. Returns the normals' sum.
glm::dvec3 node_cones(const bvh::Bvh& b, const std::vector<SkinPlane>& planes, uint32_t i,
                      std::vector<NodeCone>& out, std::vector<double>& spread) {
    const bvh::Node& node = b.nodes[i];
    NodeCone& cone = out[i];
    // atan2 of the cross and dot products: accurate to a few ulps at any angle (acos near 1
    // loses half the digits); the pad covers them, once per level.
    auto angle = [](const glm::dvec3& a, const glm::dvec3& n) {
        return std::atan2(glm::length(glm::cross(a, n)), glm::dot(a, n)) + 1e-12;
    };
    glm::dvec3 sum(0.0);
    bool defined = true;
    cone.least_ratio = cone.min_height = 0;
    if (node.leaf()) {
        for (uint32_t k = node.first; k < node.first + node.count; ++k) {
            const SkinPlane& pl = planes[b.prims[k]];
            defined = defined && pl.normal != glm::dvec3(0.0);
            sum += pl.normal;
            cone.least_ratio = std::max(cone.least_ratio, pl.least_ratio);
            cone.min_height = std::max(cone.min_height, pl.min_height);
        }
    } else {
        for (uint32_t child : {node.first, node.first + 1}) {
            sum += node_cones(b, planes, child, out, spread);
            defined = defined && out[child].usable; // a child's spread is at most its parent's
            cone.least_ratio = std::max(cone.least_ratio, out[child].least_ratio);
            cone.min_height = std::max(cone.min_height, out[child].min_height);
        }
    }
    const double len = glm::length(sum);
    if (!defined || !(len > 1e-6)) return sum; // not usable, nor is any node above it
    cone.axis = sum / len;
    double s = 0;
    if (node.leaf())
        for (uint32_t k = node.first; k < node.first + node.count; ++k)
            s = std::max(s, angle(cone.axis, planes[b.prims[k]].normal));
    else
        for (uint32_t child : {node.first, node.first + 1})
            s = std::max(s, spread[child] + angle(cone.axis, out[child].axis));
    spread[i] = s;
    // Usable below 90 degrees (wider, the bound would hardly ever pass; nor would a parent's).
    cone.usable = s < std::numbers::pi / 2;
    cone.cos_spread = std::cos(s);
    cone.sin_spread = std::sin(s);
    // How far below the box's centre the subtree's planes pass, each triangle visited once per
    // node above it (the BVH's depth times the triangles in all).
    cone.centre = 0.5 * (glm::dvec3(node.box.lo) + glm::dvec3(node.box.hi));
    cone.reach = -std::numeric_limits<double>::infinity();
    uint32_t stack[128];
    int sp = 0;
    stack[sp++] = i;
    while (sp > 0) {
        const bvh::Node& n = b.nodes[stack[--sp]];
        if (!n.leaf()) {
            if (sp + 2 > int(std::size(stack))) { cone.usable = false; return sum; } // deeper than any build
            stack[sp++] = n.first;
            stack[sp++] = n.first + 1;
            continue;
        }
        for (uint32_t k = n.first; k < n.first + n.count; ++k) {
            const SkinPlane& pl = planes[b.prims[k]];
            cone.reach = std::max(cone.reach, pl.offset - glm::dot(pl.normal, cone.centre));
        }
    }
    return sum;
}

} // namespace

SkinPlanes skin_planes(const Mesh& skin, const bvh::Bvh& skin_bvh) {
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
    if (!skin_bvh.empty()) {
        out.cones_of = &skin_bvh;
        out.nodes.assign(skin_bvh.nodes.size(), NodeCone{});
        std::vector<double> spread(skin_bvh.nodes.size(), 0.0);
        node_cones(skin_bvh, out.planes, 0, out.nodes, spread);
    }
    return out;
}

namespace {

// The lemma's test for a point at height h above a plane (or the least height over a node's):
// high enough for the rounding and, but for untilted normals, against the bound radius.
bool lemma_holds(double h, double least_h, double least_ratio, double radius) {
    return h >= least_h &&
           (least_ratio == 0 || h >= least_ratio * (radius + least_h * (kRoundingUlps / kHeightUlps)));
}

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
            if (lemma_holds(h, std::max(pl.min_height, double(point_ulps[i])), pl.least_ratio, radius[i])) continue;
            if (squared_distance(skin, tri, pts[i]) <= bound[i]) return false;
        }
        return true;
    };
    // The points a node's cone proves clear of all its triangles (NodeCone): the height bound,
    // less a margin for its own rounding, passes the tests of each triangle under the node (each
    // triangle's least height and ratio are at most the node's, and lemma_holds is monotone).
    const bool cones = planes.cones_of == &skin_bvh && planes.nodes.size() == skin_bvh.nodes.size();
    auto cleared_by_cone = [&](uint32_t n, Mask in) {
        const NodeCone& cone = planes.nodes[n];
        if (!cone.usable) return Mask(0);
        // The margin: far above the rounding of the bound's terms (each a few ulps of these, the
        // spread's atan2 padded on its own).
        const double scale = max_abs(cone.centre) + std::fabs(cone.reach);
        Mask out = 0;
        for (; in; in &= in - 1) {
            const int i = std::countr_zero(in);
            const glm::dvec3 d = glm::dvec3(pts[i]) - cone.centre;
            const double dist = glm::length(d);
            if (!(dist > 0)) continue;
            // cos(min(angle(d, axis) + spread, pi)): past pi the cone holds -d itself.
            const double c = glm::dot(d, cone.axis) / dist, s = glm::length(glm::cross(d, cone.axis)) / dist;
            const double cos_bound = c < -cone.cos_spread ? -1.0 : c * cone.cos_spread - s * cone.sin_spread;
            const double h = dist * cos_bound - cone.reach - 1e-9 * (dist + scale);
            if (h > 0 && lemma_holds(h, std::max(cone.min_height, double(point_ulps[i])), cone.least_ratio, radius[i]))
                out |= Mask(1) << i;
        }
        return out;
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
        Mask points = near(node.box, e.points);
        if (cones && points) points &= ~cleared_by_cone(e.node, points);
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
