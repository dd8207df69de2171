#include "bvh/ambiguity.h"

#include "bvh/ray_round_cone.h"
#include "bvh/ray_triangle.h"
#include "bvh/segment_bvh.h"

#include <algorithm>
#include <cmath>

namespace fg::test {
namespace {
constexpr double kU = 1.0 / 16777216.0; // 2^-24
double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }
} // namespace

bool ambiguous_for_triangle(const scene::Mesh& mesh, uint32_t triangle, const bvh::Ray& ray) {
    const glm::uvec3 t = mesh.triangles[triangle];
    const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const glm::dvec3 o(ray.origin), d(ray.dir);
    const double dl = glm::length(d);
    const glm::dvec3 e1 = b - a, e2 = c - a, n = glm::cross(e1, e2);
    const double area2 = glm::length(n);
    const double longest = std::max({glm::length(e1), glm::length(e2), glm::length(c - b)});
    const double h = area2 / longest;
    double D = std::max({max_abs(o), max_abs(a), max_abs(b), max_abs(c)});
    for (const glm::dvec3& v : {a, b, c}) D = std::max(D, glm::length(v - o));
    const double cosine = glm::dot(n, d) / (area2 * dl);
    if (std::abs(cosine) < 1e-4) return true;
    const double tp = glm::dot(a - o, n) / glm::dot(d, n); // plane distance in units of |d|
    const glm::dvec3 p = o + tp * d;
    // Barycentrics of p = a + w1 e1 + w2 e2 by sub-areas.
    const double w1 = glm::dot(glm::cross(p - a, e2), n) / (area2 * area2);
    const double w2 = glm::dot(glm::cross(e1, p - a), n) / (area2 * area2);
    const double w0 = 1.0 - w1 - w2;
    const double band_b = kAmbiguityUlps * kU * D / h;
    const double band_t = kAmbiguityUlps * kU * std::max(D, std::abs(tp) * dl);
    const bool near_edge = std::min({std::abs(w0), std::abs(w1), std::abs(w2)}) < band_b;
    const bool near_ends = std::abs(tp * dl) < band_t ||
                           (std::isfinite(ray.tmax) && std::abs((tp - ray.tmax) * dl) < band_t);
    return near_edge || near_ends;
}

bool ambiguous_for_segment(const scene::Groom& groom, uint32_t seg, const bvh::Ray& ray) {
    const glm::dvec3 p0(groom.points[seg]), p1(groom.points[seg + 1]);
    const glm::dvec3 o(ray.origin), d(ray.dir);
    const double dl = glm::length(d);
    const double r0 = groom.radii[seg], r1 = groom.radii[seg + 1];
    const double D = std::max({max_abs(o), max_abs(p0), max_abs(p1), glm::length(p0 - o), glm::length(p1 - o)});
    const double band = std::max(1e-4 * std::max(r0, r1), kAmbiguityUlps * kU * D);
    const double tmax = ray.tmax;
    const double band_t = band / dl;
    double t, s;
    // Grown: radii + band, the ray stretched by the band at both ends.
    const glm::dvec3 o_back = o - d * band_t;
    const bool grown = bvh::intersect_round_cone(o_back, d, tmax + 2.0 * band_t, glm::dvec4(p0, r0 + band),
                                                 glm::dvec4(p1, r1 + band), t, s);
    // Shrunk: radii - band (a radius at most 0 is no surface at all), the ray cut by the band.
    const bool shrunk = r0 - band > 0.0 && r1 - band > 0.0 &&
                        bvh::intersect_round_cone(o + d * band_t, d, tmax - 2.0 * band_t,
                                                  glm::dvec4(p0, r0 - band), glm::dvec4(p1, r1 - band), t, s);
    return grown != shrunk;
}

std::vector<uint32_t> all_triangle_hits(const scene::Mesh& mesh, const bvh::Ray& ray) {
    const bvh::WatertightRay wr = bvh::watertight_setup(ray.origin, ray.dir);
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        float th;
        glm::vec2 b;
        if (bvh::intersect_triangle(wr, ray.tmax, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], th, b))
            out.push_back(i);
    }
    return out;
}

std::vector<uint32_t> all_segment_hits(const scene::Groom& groom, const bvh::Ray& ray, uint32_t ignore_strand) {
    std::vector<uint32_t> out;
    for (std::size_t s = 0; s < groom.strand_count(); ++s) {
        if (s == ignore_strand) continue;
        for (uint32_t i = groom.strand_offsets[s]; i + 1 < groom.strand_offsets[s + 1]; ++i) {
            float t, u;
            if (bvh::intersect_round_cone(ray.origin, ray.dir, ray.tmax, glm::vec4(groom.points[i], groom.radii[i]),
                                          glm::vec4(groom.points[i + 1], groom.radii[i + 1]), t, u))
                out.push_back(i);
        }
    }
    return out;
}

} // namespace fg::test
