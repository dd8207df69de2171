#pragma once
// The scenes and rays both BVH benchmarks trace (bench_bvh.cpp on lavapipe, bench_embree.cpp
// with Embree), generated the same way from fixed seeds so the two see identical work.
#include "scene/groom.h"
#include "scene/mesh.h"
#include "prep/strand_prep.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fg::bench {

struct BenchRay {
    glm::vec3 origin;
    float tmax;
    glm::vec3 dir;
    uint32_t ignore_strand = 0xffffffffu; // hair rays skip this strand's segments (none: ~0)
};

// Furball: `strands` strands of `segments` segments rooted uniformly on the unit sphere, 0.4
// long, radius 0.004 at the root to 0.001 at the tip, bent a little. (The project's procedural
// generator can replace this once it has a furball preset.)
scene::Groom furball(uint32_t strands = 52000, uint32_t segments = 16);

// Occlusion rays leaving the skin: `points` random points on random triangles (area-weighted),
// `per_point` directions each in the outward hemisphere of the triangle's geometric normal
// (consecutive, as a gather pass traces them), origins offset by offset_ray_origin.
std::vector<BenchRay> skin_surface_rays(const scene::Mesh& mesh, uint32_t points, uint32_t per_point);

// Occlusion rays in the order a gather pass traces them (shaders/passes/gather.comp): a SIMD
// group's 8 lanes are `points` neighbouring shading points of one strand (s = k / points; a
// gather spaces them by the strand's own cache level N, so closer on long strands) and
// each traces ray i of the strand's `per_point` directions, uniform in the hemisphere of the
// strand's N_O (the gathers rotate one canonical sample set per strand into each point's frame).
// Index: (strand * per_point + ray) * points + point, over `strands` strands spread evenly
// through the groom; origins offset along N_O by offset_ray_origin, as the gathers do; each
// ray ignores its own strand (for the hair BVH, as the ray-traced gathers do).
std::vector<BenchRay> strand_gather_rays(const scene::PreparedHair& hair, uint32_t strands, uint32_t points,
                                         uint32_t per_point);

// Origins uniform in the mesh's bounds grown by half their size, directions uniform.
std::vector<BenchRay> random_rays(const scene::Mesh& mesh, uint32_t count);

// Rays through the furball: origins uniform on the sphere of radius 3, aimed at points uniform
// in the ball of radius 1.2.
std::vector<BenchRay> furball_rays(uint32_t count);

// FURGATHER_SHARED_DATA/bear/bear.obj and bear.tfx.
std::string bear_path();
std::string bear_groom_path();

// The bear's groom prepared on its skin (N_O from the closest skin point), as the renderer does;
// the furball's without a skin (N_O the root tangent, which is the sphere's normal), unrefined.
scene::PreparedHair bear_hair(const scene::Mesh& bear);
scene::PreparedHair furball_hair(const scene::Groom& fur);

} // namespace fg::bench
