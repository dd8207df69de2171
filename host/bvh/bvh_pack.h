#pragma once
// A host Bvh turned into the texels of shaders/shared/bvh_layout.h: inner nodes with both
// children's boxes, primitives gathered in leaf order. Pure functions, tested without a device;
// gpu_bvh.h uploads what they return.
#include "bvh/bvh.h"
#include "bvh_layout.h"
#include "scene/groom.h"
#include "scene/mesh.h"

#include <vector>

namespace fg::bvh {

// Never empty: a single-leaf or empty BVH gives one node (see bvh_layout.h).
std::vector<gpu::BvhNodeGpu> pack_nodes(const Bvh& bvh);

// One entry per Bvh::prims slot (at least one: an unused zero entry for an empty BVH, since a
// buffer cannot be empty).
std::vector<gpu::SkinTriangleGpu> pack_triangles(const Bvh& bvh, const scene::Mesh& mesh);
std::vector<gpu::HairSegmentGpu> pack_segments(const Bvh& bvh, const scene::Groom& groom);
std::vector<gpu::HairSegmentIdGpu> pack_segment_ids(const Bvh& bvh, const scene::Groom& groom);

} // namespace fg::bvh
