#pragma once
// Skins made from parameters instead of files: an icosphere and a flat plane, with exact
// normals, counter-clockwise (outside) winding, for procedural scenes and tests.
#include "scene/mesh.h"

#include <glm/glm.hpp>

namespace fg::scene {

inline constexpr int kMaxSphereSubdivisions = 8; // 20 * 4^8 = 1.3M triangles
inline constexpr int kMaxPlaneSubdivisions = 1024;

// Icosahedron split `subdivisions` times (each split: 4 triangles per triangle), its vertices
// projected onto the sphere. Throws InputError outside [0, kMaxSphereSubdivisions] or for a
// radius that is not finite and positive.
Mesh make_sphere(glm::vec3 center, float radius, int subdivisions);

// A plane in xz with normal +y, `size` x by z, split into subdivisions x subdivisions squares
// of two triangles. Throws InputError outside [1, kMaxPlaneSubdivisions] or for a bad size.
Mesh make_plane(glm::vec3 center, glm::vec2 size, int subdivisions);

} // namespace fg::scene
