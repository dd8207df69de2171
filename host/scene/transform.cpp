#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace fg::scene {

glm::mat4 trs_matrix(glm::vec3 translate, glm::vec3 rotate_degrees, glm::vec3 scale) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    m = glm::rotate(m, glm::radians(rotate_degrees.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate_degrees.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate_degrees.x), glm::vec3(1, 0, 0));
    return glm::scale(m, scale);
}

void transform_mesh(Mesh& mesh, const glm::mat4& m) {
    if (m == glm::mat4(1.0f)) return;
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m)));
    // A mirroring transform flips the winding; swap two indices to keep outside CCW.
    const bool mirrored = glm::determinant(glm::mat3(m)) < 0.0f;
    for (glm::vec3& p : mesh.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (glm::vec3& n : mesh.normals) {
        const glm::vec3 t = normal_matrix * n;
        const float len = glm::length(t);
        n = len > 0.0f ? t / len : n;
    }
    if (mirrored)
        for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
}

void transform_groom(Groom& groom, const glm::mat4& m) {
    if (m == glm::mat4(1.0f)) return;
    for (glm::vec3& p : groom.points) p = glm::vec3(m * glm::vec4(p, 1.0f));
    const float scale = std::cbrt(std::fabs(glm::determinant(glm::mat3(m))));
    for (float& r : groom.radii) r *= scale;
}

} // namespace fg::scene
