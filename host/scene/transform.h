#pragma once
// Object-to-world transforms of skins and grooms: built from translate / rotate / scale as the
// scene file gives them, and applied to meshes (normals by the inverse transpose) and grooms
// (radii by the transform's mean scale, the cube root of |det|).
#include "scene/groom.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

namespace fg::scene {

// M = T * Rz * Ry * Rx * S: scale first, then rotate about x, then y, then z (degrees), then
// translate.
glm::mat4 trs_matrix(glm::vec3 translate, glm::vec3 rotate_degrees, glm::vec3 scale);

void transform_mesh(Mesh& mesh, const glm::mat4& m);
void transform_groom(Groom& groom, const glm::mat4& m);

} // namespace fg::scene
