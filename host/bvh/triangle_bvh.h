#pragma once
// The skin BVH: one primitive per triangle of a scene::Mesh; Bvh::prims are triangle indices.
#include "bvh/bvh.h"
#include "bvh/bvh_build.h"
#include "scene/mesh.h"

namespace fg::bvh {

// Leaves of at most 4 triangles: a triangle test (3 texels) costs about as much as the 2-box
// node step (4 texels) on lavapipe, and small leaves keep the SAH honest at that price.
inline BuildOptions triangle_build_options() {
    BuildOptions o;
    o.max_leaf_size = 4;
    return o;
}

Bvh build_triangle_bvh(const scene::Mesh& mesh, const BuildOptions& options = triangle_build_options());

} // namespace fg::bvh
