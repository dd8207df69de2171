#include "bvh/interior_ball.h"

#include "bvh/ray.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace fg::bvh {
namespace {

uint64_t edge_key(uint32_t a, uint32_t b) { return uint64_t{a} << 32 | b; }

// Every directed edge once, and its reverse once: closed and consistently wound.
bool closed(const scene::Mesh& mesh, MeshPart part) {
    std::unordered_map<uint64_t, uint32_t> directed;
    directed.reserve(std::size_t(part.count) * 3);
    for (uint32_t i = part.first; i < part.first + part.count; ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        for (int k = 0; k < 3; ++k)
            if (++directed[edge_key(t[k], t[(k + 1) % 3])] != 1) return false;
    }
    for (const auto& [key, count] : directed)
        if (!directed.count(edge_key(uint32_t(key), uint32_t(key >> 32)))) return false;
    return true;
}

} // namespace

std::optional<glm::vec4> interior_ball(const scene::Mesh& mesh, MeshPart part, const glm::dvec3& origins_lo,
                                       const glm::dvec3& origins_hi) {
    if (part.count == 0 || part.first > mesh.triangles.size() || part.count > mesh.triangles.size() - part.first ||
        !closed(mesh, part))
        return std::nullopt;
    glm::dvec3 sum(0.0);
    for (uint32_t i = part.first; i < part.first + part.count; ++i)
        for (int k = 0; k < 3; ++k) sum += glm::dvec3(mesh.positions[mesh.triangles[i][k]]);
    const glm::vec3 cf(sum / double(3 * std::size_t(part.count)));
    if (!std::isfinite(cf.x) || !std::isfinite(cf.y) || !std::isfinite(cf.z)) return std::nullopt;
    const glm::dvec3 c(cf); // the centre the device tests against, exactly
    double r = std::numeric_limits<double>::infinity();
    for (uint32_t i = part.first; i < part.first + part.count; ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), d(mesh.positions[t.z]);
        const glm::dvec3 n = glm::cross(b - a, d - a); // outward: counter-clockwise seen from outside
        const double len = glm::length(n);
        if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
        r = std::min(r, glm::dot(a - c, n) / len);
    }
    const double reach = farthest_corner(c, origins_lo, origins_hi);
    r = r * (1.0 - kInteriorBallMargin) - kBallRoundingUlps * FLT_EPSILON * reach;
    if (!(r > 0.0) || !std::isfinite(r)) return std::nullopt;
    float rf = float(r);
    if (double(rf) > r) rf = std::nextafter(rf, 0.0f);
    return glm::vec4(cf, rf);
}

double farthest_corner(const glm::dvec3& c, const glm::dvec3& lo, const glm::dvec3& hi) {
    double reach = 0.0;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
        reach = std::max(reach, glm::length(corner - c));
    }
    return reach;
}

bool ray_meets_ball(const glm::vec4& ball, const glm::vec3& origin, const glm::vec3& w) {
    const glm::vec3 d = origin - glm::vec3(ball);
    float along;
    const glm::vec3 e = line_offset(d, w, along);
    const float r2 = ball.w * ball.w;
    return glm::dot(d, d) < r2 || (along > 0.0f && glm::dot(e, e) < r2);
}

} // namespace fg::bvh
