#pragma once
// A triangle mesh of skin (or other hard surface) as loaded and checked: world-space after the
// scene's transform, degenerate and non-finite triangles already dropped (and counted).
#include <glm/glm.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace fg::scene {

struct Mesh {
    std::string source;                // file it came from, for messages
    std::vector<glm::vec3> positions;  // world space
    std::vector<glm::vec3> normals;    // one per position, unit length (computed when absent)
    std::vector<glm::uvec3> triangles; // indices into positions, counter-clockwise = outside
    std::size_t dropped_triangles = 0; // degenerate, non-finite or out-of-range indices
};

} // namespace fg::scene
