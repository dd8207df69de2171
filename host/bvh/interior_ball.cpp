#include "bvh/interior_ball.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace fg::bvh {
namespace {

uint64_t edge_key(uint32_t a, uint32_t b) { return uint64_t{a} << 32 | b; }

// Every directed edge once, and its reverse once: closed and consistently wound.
bool closed(const scene::Mesh& mesh) {
    std::unordered_map<uint64_t, uint32_t> directed;
    directed.reserve(mesh.triangles.size() * 3);
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            if (++directed[edge_key(t[k], t[(k + 1) % 3])] != 1) return false;
    for (const auto& [key, count] : directed)
        if (!directed.count(edge_key(uint32_t(key), uint32_t(key >> 32)))) return false;
    return true;
}

} // namespace

std::optional<glm::vec4> interior_ball(const scene::Mesh& mesh) {
    if (mesh.triangles.empty() || !closed(mesh)) return std::nullopt;
    glm::dvec3 sum(0.0);
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) sum += glm::dvec3(mesh.positions[t[k]]);
    const glm::dvec3 c = sum / double(3 * mesh.triangles.size());
    double r = std::numeric_limits<double>::infinity();
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), d(mesh.positions[t.z]);
        const glm::dvec3 n = glm::cross(b - a, d - a); // outward: counter-clockwise seen from outside
        const double len = glm::length(n);
        if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
        r = std::min(r, glm::dot(a - c, n) / len);
    }
    if (!(r > 0.0) || !std::isfinite(r)) return std::nullopt;
    return glm::vec4(glm::vec3(c), float(r * (1.0 - kInteriorBallMargin)));
}

bool ray_meets_ball(const glm::vec4& ball, const glm::vec3& origin, const glm::vec3& w) {
    const glm::vec3 d = origin - glm::vec3(ball);
    const float p = glm::dot(d, w), q = glm::dot(d, d) - ball.w * ball.w;
    return q < 0.0f || (p < 0.0f && p * p > q);
}

} // namespace fg::bvh
