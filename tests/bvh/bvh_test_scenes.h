#pragma once
// Scenes and rays for the BVH tests: the real skins (cached), a generated groom of strands on a
// sphere, scaled and offset copies, and ray sets that aim at the numerically hard places.
#include "bvh/ray.h"
#include "scene/groom.h"
#include "scene/mesh.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace fg::test {

// FURGATHER_SHARED_DATA/<relative>, loaded once per process.
const scene::Mesh& shared_mesh(const std::string& relative);

// `strands` strands of `segments` segments rooted on the sphere of radius 1 at the origin,
// growing outward `length` with a random bend; radius linear from root_radius to tip_radius.
scene::Groom sphere_groom(uint32_t strands, uint32_t segments, float length, float root_radius,
                          float tip_radius, uint32_t seed);

// p -> p * scale + offset (radii * scale).
scene::Mesh transformed(const scene::Mesh& mesh, float scale, const glm::vec3& offset);
scene::Groom transformed(const scene::Groom& groom, float scale, const glm::vec3& offset);

// Uniform on the unit sphere.
glm::vec3 random_direction(std::mt19937& rng);

// A cube [-1, 1]^3, two triangles a face, wound counter-clockwise seen from outside.
scene::Mesh unit_cube();

// A unit sphere (subdivision 3) stretched to semi-axes 3, 1, 0.5 and turned 0.7 rad about
// (1, 1, 0): closed and convex, but no ball about its centre fits it well.
scene::Mesh tilted_ellipsoid();

// A ray origin just off a uniformly chosen point of a random triangle, on the side its winding
// faces (outward) or the other (bvh::offset_ray_origin), as a gather ray leaves the skin.
glm::vec3 point_off_skin(const scene::Mesh& mesh, std::mt19937& rng, bool outward);

// Origins uniform in the bounds grown by half their size, directions uniform; tmax infinite
// or, for every third ray, a random finite length.
std::vector<bvh::Ray> random_rays(const glm::vec3& lo, const glm::vec3& hi, std::size_t n, std::mt19937& rng);

// Rays at the hard places of a mesh, `per_kind` of each: through vertices, at the midpoints
// of edges, along edges, grazing triangles, and from points on the surface (no offset).
std::vector<bvh::Ray> adversarial_skin_rays(const scene::Mesh& mesh, std::size_t per_kind, std::mt19937& rng);

// Rays at the hard places of a groom: at points on the axis, tangent to the surface, along
// segments, and from points on the strands' surfaces.
std::vector<bvh::Ray> adversarial_hair_rays(const scene::Groom& groom, std::size_t per_kind, std::mt19937& rng);

// A point on a triangle with its geometric normal and a direction into the outward hemisphere
// (every fourth one within a few degrees of the tangent plane).
struct SurfaceSample {
    uint32_t triangle;
    glm::vec3 point, normal, dir;
};
std::vector<SurfaceSample> surface_samples(const scene::Mesh& mesh, std::size_t n, std::mt19937& rng);

// Edges shared by exactly two triangles with consistent winding: the edge's vertices (x, y)
// and the third vertex of the triangle on each side (z: of the triangle with edge x->y).
std::vector<glm::uvec4> interior_edges(const scene::Mesh& mesh);

} // namespace fg::test
