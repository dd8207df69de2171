#include "bvh/closest_point.h"

#include "bvh/closest_point_triangle.h"

#include <cmath>
#include <limits>

namespace fg::bvh {

float squared_distance_to_triangle(const scene::Mesh& mesh, uint32_t triangle, const glm::vec3& p, glm::vec3& q,
                                   glm::vec3& barycentric) {
    const glm::uvec3 t = mesh.triangles[triangle];
    q = closest_point_on_triangle(p, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]], barycentric);
    const glm::vec3 d = q - p;
    return glm::dot(d, d);
}

SurfacePoint closest_point(const Bvh& bvh, const scene::Mesh& mesh, glm::vec3 p) {
    SurfacePoint best;
    best.distance = std::numeric_limits<float>::infinity();
    if (bvh.empty()) return best;
    float best_d2 = std::numeric_limits<float>::infinity();
    // (node, squared box distance) pairs; the builder bounds the depth, so 2 per level is plenty.
    struct Entry {
        uint32_t node;
        float d2;
    };
    Entry stack[2 * 64 + 2];
    int sp = 0;
    stack[sp++] = {0, distance_squared(bvh.nodes[0].box, p)};
    while (sp > 0) {
        const Entry e = stack[--sp];
        if (e.d2 >= best_d2) continue;
        const Node& node = bvh.nodes[e.node];
        if (node.leaf()) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                const uint32_t tri = bvh.prims[i];
                glm::vec3 q, bary;
                const float d2 = squared_distance_to_triangle(mesh, tri, p, q, bary);
                if (d2 < best_d2) {
                    best_d2 = d2;
                    best = {tri, q, bary, 0.0f};
                }
            }
            continue;
        }
        const float dl = distance_squared(bvh.nodes[node.first].box, p);
        const float dr = distance_squared(bvh.nodes[node.first + 1].box, p);
        // Push the farther first so the nearer is searched first and tightens the bound.
        const bool left_first = dl <= dr;
        const Entry near{left_first ? node.first : node.first + 1, left_first ? dl : dr};
        const Entry far{left_first ? node.first + 1 : node.first, left_first ? dr : dl};
        if (far.d2 < best_d2) stack[sp++] = far;
        if (near.d2 < best_d2) stack[sp++] = near;
    }
    best.distance = std::sqrt(best_d2);
    return best;
}

} // namespace fg::bvh
