#include "bvh/triangle_bvh.h"

#include <vector>

namespace fg::bvh {

Bvh build_triangle_bvh(const scene::Mesh& mesh, const BuildOptions& options) {
    std::vector<Aabb> bounds(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        Aabb& b = bounds[i];
        for (int k = 0; k < 3; ++k) b.grow(mesh.positions.at(t[k]));
    }
    return build_bvh(bounds, {}, options);
}

} // namespace fg::bvh
