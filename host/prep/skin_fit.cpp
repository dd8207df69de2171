#include "prep/skin_fit.h"

#include "bvh/ray.h"
#include "prep/surface_frame.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace fg::scene {

double on_skin_tolerance(const glm::dvec3& p, const Mesh& skin, const bvh::SurfacePoint& sp) {
    const glm::uvec3 t = skin.triangles[sp.triangle];
    const double m = std::max({max_abs(p), max_abs(skin.positions[t.x]), max_abs(skin.positions[t.y]),
                               max_abs(skin.positions[t.z])});
    return 32.0 * FLT_EPSILON * m;
}

SkinFit fit_strand_to_skin(std::vector<glm::dvec3>& points, std::span<const float> radii,
                           const bvh::SurfacePoint& root_on_skin, const Mesh& skin,
                           const bvh::Bvh& skin_bvh, const SkinPlanes* planes) {
    SkinFit fit;
    if (points.empty() || root_on_skin.triangle == bvh::kNoHit) return fit;
    const glm::dvec3 shift = glm::dvec3(root_on_skin.position) - points[0];
    if (glm::length(shift) > on_skin_tolerance(points[0], skin, root_on_skin)) {
        for (glm::dvec3& p : points) p += shift;
        points[0] = root_on_skin.position; // exactly, not root + (closest - root) rounded
        fit.moved = true;
    }
    // On the skin now: the proof bounds every point's search by the root's triangle.
    if (planes && strand_clears_skin(points, root_on_skin.triangle, skin, skin_bvh, *planes)) {
        fit.cleared = true;
        return fit;
    }
    for (std::size_t i = 1; i < points.size(); ++i) {
        const glm::vec3 p(points[i]);
        const bvh::SurfacePoint sp = bvh::closest_point(skin_bvh, skin, p);
        const glm::dvec3 v = glm::dvec3(p) - glm::dvec3(sp.position);
        const double len = glm::length(v);
        if (len <= on_skin_tolerance(glm::dvec3(p), skin, sp)) continue;
        const glm::dvec3 n = glm::normalize(skin_direction_at(skin, sp));
        // Under the skin: away from the surface against its normal (within 60 degrees of it). A
        // point beside an open mesh's border (v in the surface's plane) is not under it.
        if (glm::dot(v, n) < -0.5 * len) {
            points[i] = glm::dvec3(sp.position) + double(radii[i]) * n;
            ++fit.lifted;
        }
    }
    return fit;
}

} // namespace fg::scene
