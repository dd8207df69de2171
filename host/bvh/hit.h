#pragma once
// What a ray query returns on the host; the GLSL structs SkinHit and HairHit carry the same.
#include "bvh/ray.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <limits>

namespace fg::bvh {

struct TriangleHit {
    float t = std::numeric_limits<float>::infinity();
    uint32_t triangle = kNoHit; // index into Mesh::triangles
    glm::vec2 barycentric{0.0f}; // weights of the triangle's 2nd and 3rd vertex
    bool hit() const { return triangle != kNoHit; }
};

struct SegmentHit {
    float t = std::numeric_limits<float>::infinity();
    uint32_t segment = kNoHit; // index of the segment's first control point in Groom::points
    uint32_t strand = kNoHit;
    float s = 0.0f;            // along the segment, 0 at its first point
    bool hit() const { return segment != kNoHit; }
};

} // namespace fg::bvh
