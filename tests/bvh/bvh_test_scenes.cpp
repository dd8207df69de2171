#include "bvh/bvh_test_scenes.h"

#include "bvh/ray_offset.h"

#include "scene/obj_reader.h"
#include "scene/procedural_skin.h"
#include "scene/transform.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>

namespace fg::test {

const scene::Mesh& shared_mesh(const std::string& relative) {
    static std::mutex m;
    static std::map<std::string, std::unique_ptr<scene::Mesh>> cache;
    std::lock_guard lock(m);
    auto& slot = cache[relative];
    if (!slot) slot = std::make_unique<scene::Mesh>(scene::load_obj(std::string(FURGATHER_SHARED_DATA) + "/" + relative));
    return *slot;
}

scene::Mesh unit_cube() {
    scene::Mesh m;
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f});
    const glm::uvec4 faces[] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const glm::uvec4& f : faces) {
        m.triangles.push_back({f.x, f.y, f.z});
        m.triangles.push_back({f.x, f.z, f.w});
    }
    return m;
}

scene::Mesh tilted_ellipsoid() {
    scene::Mesh m = scene::make_sphere({0, 0, 0}, 1.0f, 3);
    scene::transform_mesh(m, glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(1, 1, 0)),
                                        glm::vec3(3.0f, 1.0f, 0.5f)));
    return m;
}

glm::vec3 point_off_skin(const scene::Mesh& mesh, std::mt19937& rng, bool outward) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::uniform_int_distribution<std::size_t> tri(0, mesh.triangles.size() - 1);
    const glm::uvec3 t = mesh.triangles[tri(rng)];
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    float s = u(rng), r = u(rng);
    if (s + r > 1.0f) s = 1.0f - s, r = 1.0f - r;
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    return bvh::offset_ray_origin(a + s * (b - a) + r * (c - a), outward ? n : -n);
}

glm::vec3 random_direction(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (;;) {
        const glm::vec3 v(u(rng), u(rng), u(rng));
        const float l2 = glm::dot(v, v);
        if (l2 > 1e-4f && l2 <= 1.0f) return v / std::sqrt(l2);
    }
}

scene::Groom sphere_groom(uint32_t strands, uint32_t segments, float length, float root_radius,
                          float tip_radius, uint32_t seed) {
    std::mt19937 rng(seed);
    scene::Groom g;
    g.source = "sphere groom";
    g.strand_offsets.push_back(0);
    const float step = length / static_cast<float>(segments);
    for (uint32_t s = 0; s < strands; ++s) {
        const glm::vec3 root = random_direction(rng);
        glm::vec3 dir = root;
        const glm::vec3 bend = random_direction(rng) * 0.15f;
        glm::vec3 p = root;
        for (uint32_t i = 0; i <= segments; ++i) {
            const float f = static_cast<float>(i) / static_cast<float>(segments);
            g.points.push_back(p);
            g.radii.push_back(root_radius + f * (tip_radius - root_radius));
            dir = glm::normalize(dir + bend);
            p += step * dir;
        }
        g.strand_offsets.push_back(static_cast<uint32_t>(g.points.size()));
    }
    return g;
}

scene::Mesh transformed(const scene::Mesh& mesh, float scale, const glm::vec3& offset) {
    scene::Mesh m = mesh;
    for (glm::vec3& p : m.positions) p = p * scale + offset;
    return m;
}

scene::Groom transformed(const scene::Groom& groom, float scale, const glm::vec3& offset) {
    scene::Groom g = groom;
    for (glm::vec3& p : g.points) p = p * scale + offset;
    for (float& r : g.radii) r *= scale;
    return g;
}

std::vector<bvh::Ray> random_rays(const glm::vec3& lo, const glm::vec3& hi, std::size_t n, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const glm::vec3 size = hi - lo;
    std::vector<bvh::Ray> rays;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 o = lo - 0.5f * size + 2.0f * size * glm::vec3(u(rng), u(rng), u(rng));
        const float tmax = i % 3 == 2 ? glm::length(size) * u(rng) : std::numeric_limits<float>::infinity();
        rays.push_back({o, random_direction(rng), tmax});
    }
    return rays;
}

namespace {
glm::vec3 bounds_size(const std::vector<glm::vec3>& points, glm::vec3& lo) {
    lo = glm::vec3(std::numeric_limits<float>::infinity());
    glm::vec3 hi = -lo;
    for (const glm::vec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return hi - lo;
}
} // namespace

std::vector<bvh::Ray> adversarial_skin_rays(const scene::Mesh& mesh, std::size_t per_kind, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    glm::vec3 lo;
    const glm::vec3 size = bounds_size(mesh.positions, lo);
    const auto outside = [&] { return lo - 0.5f * size + 2.0f * size * glm::vec3(u(rng), u(rng), u(rng)); };
    const auto tri = [&] { return mesh.triangles[rng() % mesh.triangles.size()]; };
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<bvh::Ray> rays;
    for (std::size_t i = 0; i < per_kind; ++i) {
        // Through a vertex.
        const glm::vec3 o = outside();
        rays.push_back({o, mesh.positions[tri()[0]] - o, inf});
        // At the midpoint of an edge (tmax just past it: the ray must end on the surface).
        const glm::uvec3 t = tri();
        const glm::vec3 m = 0.5f * (mesh.positions[t[0]] + mesh.positions[t[1]]);
        const glm::vec3 o2 = outside();
        rays.push_back({o2, m - o2, inf});
        // Along an edge, from beyond one end.
        const glm::vec3 e = mesh.positions[t[1]] - mesh.positions[t[0]];
        rays.push_back({mesh.positions[t[0]] - e * (0.5f + u(rng)), e, inf});
        // Grazing: from just above a triangle's plane, parallel to it.
        const glm::vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        const glm::vec3 centre = (a + b + c) / 3.0f;
        const glm::vec3 along = glm::normalize(glm::cross(n, random_direction(rng)));
        const float height = glm::length(e) * std::pow(10.0f, -1.0f - 5.0f * u(rng));
        rays.push_back({centre + n * height - along * glm::length(e), along, inf});
        // From a point on the surface, in any direction.
        const float s = u(rng), r = u(rng) * (1.0f - s);
        rays.push_back({a + s * (b - a) + r * (c - a), random_direction(rng), inf});
    }
    return rays;
}

std::vector<bvh::Ray> adversarial_hair_rays(const scene::Groom& groom, std::size_t per_kind, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    glm::vec3 lo;
    const glm::vec3 size = bounds_size(groom.points, lo);
    const auto outside = [&] { return lo - 0.5f * size + 2.0f * size * glm::vec3(u(rng), u(rng), u(rng)); };
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<bvh::Ray> rays;
    for (std::size_t i = 0; i < per_kind; ++i) {
        const uint32_t strand = static_cast<uint32_t>(rng() % groom.strand_count());
        const uint32_t first = groom.strand_offsets[strand];
        const uint32_t seg = first + static_cast<uint32_t>(rng() % (groom.point_count(strand) - 1));
        const glm::vec3 p0 = groom.points[seg], p1 = groom.points[seg + 1];
        const float r = 0.5f * (groom.radii[seg] + groom.radii[seg + 1]);
        const glm::vec3 axis = glm::normalize(p1 - p0);
        const glm::vec3 side = glm::normalize(glm::cross(axis, random_direction(rng)));
        const glm::vec3 mid = p0 + u(rng) * (p1 - p0);
        // At a point on the axis.
        const glm::vec3 o = outside();
        rays.push_back({o, mid - o, inf});
        // Tangent to the surface: aimed at a point one radius off the axis, across it.
        const glm::vec3 across = glm::normalize(glm::cross(axis, side));
        rays.push_back({mid + side * r - across * size.x, across, inf});
        // Along the segment, from before its start.
        rays.push_back({p0 - (p1 - p0) * (0.5f + u(rng)), p1 - p0, inf});
        // From a point on the strand's surface, outward (these start on their own strand).
        rays.push_back({mid + side * r, glm::normalize(side + 0.5f * random_direction(rng)), inf});
        // At a joint between segments (their caps meet there).
        const glm::vec3 o2 = outside();
        rays.push_back({o2, p0 - o2, inf});
    }
    return rays;
}

std::vector<SurfaceSample> surface_samples(const scene::Mesh& mesh, std::size_t n, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<SurfaceSample> out;
    for (std::size_t i = 0; i < n; ++i) {
        const uint32_t ti = static_cast<uint32_t>(rng() % mesh.triangles.size());
        const glm::uvec3 t = mesh.triangles[ti];
        const glm::vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        float s = u(rng), r = u(rng);
        if (s + r > 1.0f) {
            s = 1.0f - s;
            r = 1.0f - r;
        }
        // Barycentric interpolation as a renderer computes a hit point: rounded, off the plane.
        const glm::vec3 p = a + s * (b - a) + r * (c - a);
        const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
        glm::vec3 d = random_direction(rng);
        if (glm::dot(d, normal) < 0.0f) d = -d;
        if (i % 4 == 0) d = glm::normalize(d - glm::dot(d, normal) * normal + normal * 0.01f * u(rng)); // grazing
        out.push_back({ti, p, normal, d});
    }
    return out;
}

std::vector<glm::uvec4> interior_edges(const scene::Mesh& mesh) {
    // Directed edge -> (uses, opposite vertex).
    std::map<std::pair<uint32_t, uint32_t>, std::pair<int, uint32_t>> directed;
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            auto& slot = directed[{t[k], t[(k + 1) % 3]}];
            ++slot.first;
            slot.second = t[(k + 2) % 3];
        }
    std::vector<glm::uvec4> out;
    for (const auto& [e, use] : directed) {
        if (use.first != 1 || e.first > e.second) continue;
        const auto twin = directed.find({e.second, e.first});
        if (twin != directed.end() && twin->second.first == 1)
            out.push_back({e.first, e.second, use.second, twin->second.second});
    }
    return out;
}

} // namespace fg::test
