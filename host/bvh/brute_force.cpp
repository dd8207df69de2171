#include "bvh/brute_force.h"

#include "bvh/closest_point_triangle.h"
#include "bvh/ray_round_cone.h"
#include "bvh/ray_triangle.h"

#include <cmath>

namespace fg::bvh {

TriangleHit brute_closest_hit(const scene::Mesh& mesh, const Ray& ray) {
    const WatertightRay wr = watertight_setup(ray.origin, ray.dir);
    TriangleHit best;
    float tmax = ray.tmax;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        float th;
        glm::vec2 b;
        if (intersect_triangle(wr, tmax, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], th, b)) {
            tmax = th;
            best = {th, static_cast<uint32_t>(i), b};
        }
    }
    return best;
}

bool brute_any_hit(const scene::Mesh& mesh, const Ray& ray) {
    const WatertightRay wr = watertight_setup(ray.origin, ray.dir);
    for (const glm::uvec3& t : mesh.triangles) {
        float th;
        glm::vec2 b;
        if (intersect_triangle(wr, ray.tmax, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], th, b))
            return true;
    }
    return false;
}

namespace {
template <class F> void for_each_segment(const scene::Groom& groom, uint32_t ignore_strand, F&& f) {
    for (std::size_t s = 0; s < groom.strand_count(); ++s) {
        if (s == ignore_strand) continue;
        for (uint32_t i = groom.strand_offsets[s]; i + 1 < groom.strand_offsets[s + 1]; ++i)
            if (!f(static_cast<uint32_t>(s), i)) return;
    }
}
glm::vec4 point_radius(const scene::Groom& g, uint32_t i) { return {g.points[i], g.radii[i]}; }
} // namespace

SegmentHit brute_closest_hit(const scene::Groom& groom, const Ray& ray, uint32_t ignore_strand) {
    SegmentHit best;
    float tmax = ray.tmax;
    for_each_segment(groom, ignore_strand, [&](uint32_t strand, uint32_t i) {
        float t, s;
        if (intersect_round_cone(ray.origin, ray.dir, tmax, point_radius(groom, i),
                                 point_radius(groom, i + 1), t, s)) {
            tmax = t;
            best = {t, i, strand, s};
        }
        return true;
    });
    return best;
}

bool brute_any_hit(const scene::Groom& groom, const Ray& ray, uint32_t ignore_strand) {
    bool hit = false;
    for_each_segment(groom, ignore_strand, [&](uint32_t, uint32_t i) {
        float t, s;
        hit = intersect_round_cone(ray.origin, ray.dir, ray.tmax, point_radius(groom, i),
                                   point_radius(groom, i + 1), t, s);
        return !hit;
    });
    return hit;
}

SurfacePoint brute_closest_point(const scene::Mesh& mesh, glm::vec3 p) {
    SurfacePoint best;
    best.distance = std::numeric_limits<float>::infinity();
    float best_d2 = best.distance;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        glm::vec3 bary;
        const glm::vec3 q = closest_point_on_triangle(p, mesh.positions[t[0]], mesh.positions[t[1]],
                                                      mesh.positions[t[2]], bary);
        const float d2 = glm::dot(q - p, q - p);
        if (d2 < best_d2) {
            best_d2 = d2;
            best = {static_cast<uint32_t>(i), q, bary, 0.0f};
        }
    }
    best.distance = std::sqrt(best_d2);
    return best;
}

} // namespace fg::bvh
