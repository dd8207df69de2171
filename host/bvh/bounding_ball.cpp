#include "bvh/bounding_ball.h"

#include "bvh/interior_ball.h"
#include "bvh/ray.h"

#include <cfloat>
#include <cmath>

namespace fg::bvh {

std::optional<glm::vec4> bounding_ball(const scene::Mesh& mesh, const glm::dvec3& origins_lo,
                                       const glm::dvec3& origins_hi) {
    if (mesh.triangles.empty()) return std::nullopt;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p(mesh.positions[t[k]]);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    const glm::vec3 cf(0.5 * (lo + hi));
    if (!std::isfinite(cf.x) || !std::isfinite(cf.y) || !std::isfinite(cf.z)) return std::nullopt;
    const glm::dvec3 c(cf); // the centre the device tests against, exactly
    double r = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) r = std::max(r, glm::length(glm::dvec3(mesh.positions[t[k]]) - c));
    const double reach = std::max(r, farthest_corner(c, origins_lo, origins_hi)); // a ray origin or vertex
    r = r * (1.0 + kInteriorBallMargin) + kBallRoundingUlps * FLT_EPSILON * reach;
    if (!std::isfinite(r)) return std::nullopt;
    float rf = float(r);
    if (double(rf) < r) rf = std::nextafter(rf, INFINITY);
    return glm::vec4(cf, rf);
}

bool ray_may_reach_ball(const glm::vec4& ball, const glm::vec3& origin, const glm::vec3& w) {
    const glm::vec3 d = origin - glm::vec3(ball);
    float along;
    const glm::vec3 e = line_offset(d, w, along);
    const float r2 = ball.w * ball.w;
    return !(glm::dot(d, d) > r2) || (along > 0.0f && glm::dot(e, e) < r2);
}

} // namespace fg::bvh
