#include "scene/procedural_skin.h"

#include "core/error.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace fg::scene {

Mesh make_sphere(glm::vec3 center, float radius, int subdivisions) {
    if (subdivisions < 0 || subdivisions > kMaxSphereSubdivisions)
        throw InputError("sphere: subdivisions must be in [0, " +
                         std::to_string(kMaxSphereSubdivisions) + "], got " +
                         std::to_string(subdivisions));
    if (!(std::isfinite(radius) && radius > 0.0f))
        throw InputError("sphere: radius must be finite and positive");
    // Unit icosahedron: the 12 vertices are the cyclic permutations of (0, +-1, +-phi).
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> unit = {
        {-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi}, {0, 1, phi},
        {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1},  {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
    for (auto& v : unit) v = glm::normalize(v);
    std::vector<glm::uvec3> tris = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::unordered_map<uint64_t, uint32_t> midpoints;
        auto midpoint = [&](uint32_t a, uint32_t b) {
            const uint64_t key = a < b ? (uint64_t{a} << 32 | b) : (uint64_t{b} << 32 | a);
            auto [it, inserted] = midpoints.try_emplace(key, static_cast<uint32_t>(unit.size()));
            if (inserted) unit.push_back(glm::normalize(unit[a] + unit[b]));
            return it->second;
        };
        std::vector<glm::uvec3> next;
        next.reserve(tris.size() * 4);
        for (const glm::uvec3 t : tris) {
            const uint32_t ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z), ca = midpoint(t.z, t.x);
            next.push_back({t.x, ab, ca});
            next.push_back({t.y, bc, ab});
            next.push_back({t.z, ca, bc});
            next.push_back({ab, bc, ca});
        }
        tris = std::move(next);
    }
    Mesh m;
    m.source = "sphere";
    m.positions.reserve(unit.size());
    m.normals.reserve(unit.size());
    for (const glm::dvec3& u : unit) {
        m.positions.push_back(glm::vec3(glm::dvec3(center) + u * static_cast<double>(radius)));
        m.normals.push_back(glm::vec3(u));
    }
    m.triangles = std::move(tris);
    return m;
}

Mesh make_plane(glm::vec3 center, glm::vec2 size, int subdivisions) {
    if (subdivisions < 1 || subdivisions > kMaxPlaneSubdivisions)
        throw InputError("plane: subdivisions must be in [1, " +
                         std::to_string(kMaxPlaneSubdivisions) + "], got " +
                         std::to_string(subdivisions));
    if (!(std::isfinite(size.x) && std::isfinite(size.y) && size.x > 0.0f && size.y > 0.0f))
        throw InputError("plane: size must be finite and positive");
    Mesh m;
    m.source = "plane";
    const uint32_t n = static_cast<uint32_t>(subdivisions);
    for (uint32_t j = 0; j <= n; ++j) {
        for (uint32_t i = 0; i <= n; ++i) {
            const float u = static_cast<float>(i) / static_cast<float>(n) - 0.5f;
            const float v = static_cast<float>(j) / static_cast<float>(n) - 0.5f;
            m.positions.push_back(center + glm::vec3(u * size.x, 0.0f, v * size.y));
            m.normals.push_back({0.0f, 1.0f, 0.0f});
        }
    }
    // Seen from +y, (x, z) -> (x+1, z) -> (x, z+1) turns clockwise, so each square's triangles
    // list the +z neighbour second to make cross(v1 - v0, v2 - v0) point up.
    for (uint32_t j = 0; j < n; ++j) {
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            m.triangles.push_back({a, c, b});
            m.triangles.push_back({b, c, d});
        }
    }
    return m;
}

} // namespace fg::scene
