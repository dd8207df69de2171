#include "bvh/traverse.h"

#include "bvh/ray_round_cone.h"
#include "bvh/ray_triangle.h"

namespace fg::bvh {
namespace {

// Calls leaf(first, count, tmax&) for every leaf whose box the ray enters before tmax; leaf
// may shrink tmax (closest hit) and returns true to stop (any hit).
template <class Leaf> void traverse(const Bvh& bvh, const Ray& ray, float& tmax, Leaf&& leaf) {
    if (bvh.empty()) return;
    const glm::vec3 inv = safe_inverse(ray.dir);
    struct Entry {
        uint32_t node;
        float entry;
    };
    Entry stack[66];
    int sp = 0;
    const Node& root = bvh.nodes[0];
    const float root_entry = ray_box_entry(ray.origin, inv, tmax, root.box.lo, root.box.hi);
    if (root_entry == std::numeric_limits<float>::infinity()) return;
    stack[sp++] = {0, root_entry};
    while (sp > 0) {
        const Entry e = stack[--sp];
        if (e.entry >= tmax) continue;
        const Node& node = bvh.nodes[e.node];
        if (node.leaf()) {
            if (leaf(node.first, node.count, tmax)) return;
            continue;
        }
        const Node& l = bvh.nodes[node.first];
        const Node& r = bvh.nodes[node.first + 1];
        const float tl = ray_box_entry(ray.origin, inv, tmax, l.box.lo, l.box.hi);
        const float tr = ray_box_entry(ray.origin, inv, tmax, r.box.lo, r.box.hi);
        const bool left_first = tl <= tr;
        const Entry near{left_first ? node.first : node.first + 1, left_first ? tl : tr};
        const Entry far{left_first ? node.first + 1 : node.first, left_first ? tr : tl};
        if (far.entry < tmax) stack[sp++] = far;
        if (near.entry < tmax) stack[sp++] = near;
    }
}

glm::vec4 point_radius(const scene::Groom& g, uint32_t i) { return {g.points[i], g.radii[i]}; }

} // namespace

TriangleHit closest_hit(const Bvh& bvh, const scene::Mesh& mesh, const Ray& ray) {
    const WatertightRay wr = watertight_setup(ray.origin, ray.dir);
    TriangleHit best;
    float tmax = ray.tmax;
    traverse(bvh, ray, tmax, [&](uint32_t first, uint32_t count, float& t_max) {
        for (uint32_t i = first; i < first + count; ++i) {
            const glm::uvec3 t = mesh.triangles[bvh.prims[i]];
            float th;
            glm::vec2 b;
            if (intersect_triangle(wr, t_max, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], th, b)) {
                t_max = th;
                best = {th, bvh.prims[i], b};
            }
        }
        return false;
    });
    return best;
}

bool any_hit(const Bvh& bvh, const scene::Mesh& mesh, const Ray& ray) {
    const WatertightRay wr = watertight_setup(ray.origin, ray.dir);
    bool hit = false;
    float tmax = ray.tmax;
    traverse(bvh, ray, tmax, [&](uint32_t first, uint32_t count, float& t_max) {
        for (uint32_t i = first; i < first + count && !hit; ++i) {
            const glm::uvec3 t = mesh.triangles[bvh.prims[i]];
            float th;
            glm::vec2 b;
            hit = intersect_triangle(wr, t_max, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], th, b);
        }
        return hit;
    });
    return hit;
}

SegmentHit closest_hit(const Bvh& bvh, const scene::Groom& groom, const std::vector<uint32_t>& strand_of,
                       const Ray& ray, uint32_t ignore_strand) {
    SegmentHit best;
    float tmax = ray.tmax;
    traverse(bvh, ray, tmax, [&](uint32_t first, uint32_t count, float& t_max) {
        for (uint32_t i = first; i < first + count; ++i) {
            const uint32_t seg = bvh.prims[i];
            float t, s;
            if (strand_of[seg] != ignore_strand &&
                intersect_round_cone(ray.origin, ray.dir, t_max, point_radius(groom, seg),
                                     point_radius(groom, seg + 1), t, s)) {
                t_max = t;
                best = {t, seg, strand_of[seg], s};
            }
        }
        return false;
    });
    return best;
}

bool any_hit(const Bvh& bvh, const scene::Groom& groom, const std::vector<uint32_t>& strand_of,
             const Ray& ray, uint32_t ignore_strand) {
    bool hit = false;
    float tmax = ray.tmax;
    traverse(bvh, ray, tmax, [&](uint32_t first, uint32_t count, float& t_max) {
        for (uint32_t i = first; i < first + count && !hit; ++i) {
            const uint32_t seg = bvh.prims[i];
            float t, s;
            hit = strand_of[seg] != ignore_strand &&
                  intersect_round_cone(ray.origin, ray.dir, t_max, point_radius(groom, seg),
                                       point_radius(groom, seg + 1), t, s);
        }
        return hit;
    });
    return hit;
}

} // namespace fg::bvh
