#pragma once
// The scenes and rays both BVH benchmarks trace (bench_bvh.cpp on lavapipe, bench_embree.cpp
// with Embree), generated the same way from fixed seeds so the two see identical work.
#include "scene/groom.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fg::bench {

struct BenchRay {
    glm::vec3 origin;
    float tmax;
    glm::vec3 dir;
    float pad;
};

// Furball: `strands` strands of `segments` segments rooted uniformly on the unit sphere, 0.4
// long, radius 0.004 at the root to 0.001 at the tip, bent a little. (The project's procedural
// generator can replace this once it has a furball preset.)
scene::Groom furball(uint32_t strands = 52000, uint32_t segments = 16);

// Occlusion rays leaving the skin: `points` random points on random triangles (area-weighted),
// `per_point` directions each in the outward hemisphere of the triangle's geometric normal
// (consecutive, as a gather pass traces them), origins offset by offset_ray_origin.
std::vector<BenchRay> skin_surface_rays(const scene::Mesh& mesh, uint32_t points, uint32_t per_point);

// Origins uniform in the mesh's bounds grown by half their size, directions uniform.
std::vector<BenchRay> random_rays(const scene::Mesh& mesh, uint32_t count);

// Rays through the furball: origins uniform on the sphere of radius 3, aimed at points uniform
// in the ball of radius 1.2.
std::vector<BenchRay> furball_rays(uint32_t count);

// FURGATHER_SHARED_DATA/bear/bear.obj.
std::string bear_path();

} // namespace fg::bench
