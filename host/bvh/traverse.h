#pragma once
// Host ray traversal of a Bvh: closest hit and any hit for skin and hair, nearer child first.
// The same queries as shaders/lib/bvh_skin.glsl and bvh_hair.glsl, for host-side uses (tools,
// tests, benchmarks' scalar reference).
#include "bvh/bvh.h"
#include "bvh/hit.h"
#include "scene/groom.h"
#include "scene/mesh.h"

namespace fg::bvh {

TriangleHit closest_hit(const Bvh& bvh, const scene::Mesh& mesh, const Ray& ray);
bool any_hit(const Bvh& bvh, const scene::Mesh& mesh, const Ray& ray);

// `bvh` from build_segment_bvh(groom); `strand_of` from strand_of_points(groom). Segments of
// `ignore_strand` are skipped (kNoHit: none).
SegmentHit closest_hit(const Bvh& bvh, const scene::Groom& groom, const std::vector<uint32_t>& strand_of,
                       const Ray& ray, uint32_t ignore_strand = kNoHit);
bool any_hit(const Bvh& bvh, const scene::Groom& groom, const std::vector<uint32_t>& strand_of,
             const Ray& ray, uint32_t ignore_strand = kNoHit);

} // namespace fg::bvh
