#pragma once
// Hair strands as loaded and checked: polylines of control points, root first, in world space.
// Strands with fewer than two distinct finite points are dropped (and counted).
#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fg::scene {

struct Groom {
    std::string source;                   // file (or "procedural") for messages
    std::vector<glm::vec3> points;        // every strand's control points, one strand after another
    std::vector<float> radii;             // one per point
    std::vector<uint32_t> strand_offsets; // strand i is points[offsets[i] .. offsets[i+1])
    std::size_t dropped_strands = 0;

    std::size_t strand_count() const {
        return strand_offsets.empty() ? 0 : strand_offsets.size() - 1;
    }
    std::size_t point_count(std::size_t strand) const {
        return strand_offsets[strand + 1] - strand_offsets[strand];
    }
};

} // namespace fg::scene
