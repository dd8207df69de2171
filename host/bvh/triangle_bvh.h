#pragma once
// The skin BVH: one primitive per triangle of a scene::Mesh; Bvh::prims are triangle indices.
#include "bvh/bvh.h"
#include "bvh/bvh_build.h"
#include "scene/mesh.h"

namespace fg::bvh {

// Leaves of at most 4 triangles: a triangle test (3 texels) costs about as much as the 2-box
// node step (2 texels and the boxes' decoding) on lavapipe, and small leaves keep the SAH honest
// at that price (leaves of 2 or 8, or a node cost of 0.7, traced the bear's skin no faster).
inline BuildOptions triangle_build_options() {
    BuildOptions o;
    o.max_leaf_size = 4;
    return o;
}

Bvh build_triangle_bvh(const scene::Mesh& mesh, const BuildOptions& options = triangle_build_options());

} // namespace fg::bvh
