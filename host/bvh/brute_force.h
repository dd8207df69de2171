#pragma once
// The references the BVH queries are tested against: every primitive tested, with the same
// intersection routines as the traversals (ray_triangle.h, ray_round_cone.h,
// closest_point_triangle.h), so a disagreement is the traversal's fault.
#include "bvh/closest_point.h"
#include "bvh/hit.h"
#include "scene/groom.h"
#include "scene/mesh.h"

namespace fg::bvh {

TriangleHit brute_closest_hit(const scene::Mesh& mesh, const Ray& ray);
bool brute_any_hit(const scene::Mesh& mesh, const Ray& ray);

// Segments of strand `ignore_strand` are skipped (kNoHit: none).
SegmentHit brute_closest_hit(const scene::Groom& groom, const Ray& ray, uint32_t ignore_strand = kNoHit);
bool brute_any_hit(const scene::Groom& groom, const Ray& ray, uint32_t ignore_strand = kNoHit);

SurfacePoint brute_closest_point(const scene::Mesh& mesh, glm::vec3 p);

} // namespace fg::bvh
