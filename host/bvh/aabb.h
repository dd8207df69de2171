#pragma once
// Axis-aligned bounding boxes for the BVH builders and queries. An empty box has lo = +inf and
// hi = -inf, so growing it by anything gives exactly that thing's box.
#include <glm/glm.hpp>

#include <limits>

namespace fg::bvh {

struct Aabb {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};

    void grow(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Aabb& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    glm::vec3 extent() const { return hi - lo; }
    glm::vec3 center() const { return 0.5f * (lo + hi); }
    // Half the surface area: the SAH only compares areas, so the factor 2 is left out.
    float half_area() const {
        if (empty()) return 0.0f;
        const glm::vec3 e = hi - lo;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

// Squared distance from p to the box (0 inside): the lower bound of the closest-point search.
inline float distance_squared(const Aabb& b, const glm::vec3& p) {
    const glm::vec3 d = glm::max(glm::max(b.lo - p, p - b.hi), glm::vec3(0.0f));
    return glm::dot(d, d);
}

} // namespace fg::bvh
