#pragma once
// Conservative proofs that rays cannot reach the skin, for exact culling of gather rays
// (shaders/shared/ray_cull_layout.h). A ray is described by where it may start (a hull of
// origins) and where it may point (a cone holding one octahedral direction bin). Every test
// errs towards "may hit": a wrong "may hit" only costs a traversal, a wrong "cannot" would
// change the image.
#include "ray_cull_layout.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace fg::bvh {

// Octahedral bin of direction w (need not be unit), the twin of ray_cull_bin() in
// shaders/lib/ray_cull.glsl: row * side + col on a side x side grid.
uint32_t direction_bin(const glm::vec3& w, uint32_t side);

// Directions within half_angle (< pi/2) of the unit axis; its sine cached for the plane test.
struct DirectionCone {
    glm::dvec3 axis{0.0, 0.0, 1.0};
    double half_angle = 0.0;
    double sin_half = 0.0;
};
DirectionCone make_cone(const glm::dvec3& axis, double half_angle);

// The cone holding every direction of octahedral cell (col, row) of a side x side grid (side a
// even number), widened by kDirectionMargin for a float direction binned next door.
DirectionCone cell_cone(uint32_t side, uint32_t col, uint32_t row);
constexpr double kDirectionMargin = 1e-4; // radians

// One bit per bin of a kRayCullSide^2 grid: set where a ray may hit.
static_assert(gpu::kRayCullBins % 32 == 0);
using DirectionMask = std::array<uint32_t, gpu::kRayCullBins / 32>;

// The points a ray may start from: the convex hull of `points` grown by a cube of half-size
// `grow` (the ray origin's offset and rounding).
struct OriginHull {
    std::vector<glm::dvec3> points;
    double grow = 0.0;
};

// The skin's support function h(m) = max over its vertices of dot(v, m), tabulated at the
// centres m_k of a side x side octahedral grid. Every skin point x has dot(x, m_k) <= h(m_k),
// so a ray starting above that plane (dot(o, m_k) > h(m_k)) along a direction w with
// dot(w, m_k) > 0 never reaches the skin. For each m_k, the bins whose whole cone lies in
// dot(w, m_k) > 0 are precomputed: a mask is the bins no usable plane clears, in K tests.
// Exact for convex skin (the furball: what the skin's horizon allows); a concave skin (the
// bear) clears only what lies beyond its outer hull.
class SkinSupport {
public:
    explicit SkinSupport(const scene::Mesh& mesh, uint32_t side = 32);
    DirectionMask mask(const OriginHull& origins) const;
    std::size_t planes() const { return support_.size(); }

private:
    // Per plane, as float arrays that the compiler vectorizes: m_k, |m_k|_1, h(m_k) rounded up.
    std::vector<float> mx_, my_, mz_, ml1_, support_;
    std::vector<DirectionMask> clears_;
    double margin_ = 0.0;
};

} // namespace fg::bvh
