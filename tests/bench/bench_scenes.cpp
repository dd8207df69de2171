#include "bench/bench_scenes.h"

#include "bvh/ray_offset.h"
#include "bvh/triangle_bvh.h"
#include "scene/tfx_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace fg::bench {
namespace {

glm::vec3 direction(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (;;) {
        const glm::vec3 v(u(rng), u(rng), u(rng));
        const float l2 = glm::dot(v, v);
        if (l2 > 1e-4f && l2 <= 1.0f) return v / std::sqrt(l2);
    }
}

constexpr float kInf = std::numeric_limits<float>::infinity();

} // namespace

scene::Groom furball(uint32_t strands, uint32_t segments) {
    std::mt19937 rng(52);
    scene::Groom g;
    g.source = "furball";
    g.strand_offsets.reserve(strands + 1);
    g.points.reserve(static_cast<std::size_t>(strands) * (segments + 1));
    g.radii.reserve(g.points.capacity());
    g.strand_offsets.push_back(0);
    const float length = 0.4f, step = length / static_cast<float>(segments);
    for (uint32_t s = 0; s < strands; ++s) {
        const glm::vec3 root = direction(rng);
        const glm::vec3 bend = direction(rng) * 0.1f;
        glm::vec3 p = root, dir = root;
        for (uint32_t i = 0; i <= segments; ++i) {
            const float f = static_cast<float>(i) / static_cast<float>(segments);
            g.points.push_back(p);
            g.radii.push_back(0.004f + f * (0.001f - 0.004f));
            dir = glm::normalize(dir + bend);
            p += step * dir;
        }
        g.strand_offsets.push_back(static_cast<uint32_t>(g.points.size()));
    }
    return g;
}

std::vector<BenchRay> skin_surface_rays(const scene::Mesh& mesh, uint32_t points, uint32_t per_point) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    // Area-weighted triangle choice, so points spread as strand roots do.
    std::vector<double> cdf(mesh.triangles.size());
    double total = 0.0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i];
        total += glm::length(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]));
        cdf[i] = total;
    }
    std::uniform_real_distribution<double> ud(0.0, total);
    std::vector<BenchRay> rays;
    rays.reserve(static_cast<std::size_t>(points) * per_point);
    for (uint32_t i = 0; i < points; ++i) {
        const std::size_t ti = static_cast<std::size_t>(std::lower_bound(cdf.begin(), cdf.end(), ud(rng)) - cdf.begin());
        const glm::uvec3 t = mesh.triangles[std::min(ti, cdf.size() - 1)];
        const glm::vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        float s = u(rng), r = u(rng);
        if (s + r > 1.0f) {
            s = 1.0f - s;
            r = 1.0f - r;
        }
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        const glm::vec3 o = bvh::offset_ray_origin(a + s * (b - a) + r * (c - a), n);
        for (uint32_t k = 0; k < per_point; ++k) {
            glm::vec3 d = direction(rng);
            if (glm::dot(d, n) < 0.0f) d = -d;
            rays.push_back({o, kInf, d});
        }
    }
    return rays;
}

std::vector<BenchRay> strand_gather_rays(const scene::PreparedHair& hair, uint32_t strands, uint32_t points,
                                         uint32_t per_point) {
    std::mt19937 rng(10);
    const std::size_t total = hair.hair.strand_count();
    std::vector<BenchRay> rays;
    rays.reserve(static_cast<std::size_t>(strands) * points * per_point);
    std::vector<glm::vec3> dirs(per_point), origins(points);
    for (uint32_t k = 0; k < strands; ++k) {
        const std::size_t s = k * total / strands;
        const uint32_t first = hair.hair.strand_offsets[s], end = hair.hair.strand_offsets[s + 1];
        const glm::vec3 n = hair.occlusion_normals[s];
        for (uint32_t j = 0; j < points; ++j) {
            // The point at arc s = j / points on the strand's polyline.
            const float target = static_cast<float>(j) / static_cast<float>(points);
            uint32_t i = first;
            while (i + 2 < end && hair.arc[i + 1] < target) ++i;
            const float span = hair.arc[i + 1] - hair.arc[i];
            const float f = span > 0.0f ? std::clamp((target - hair.arc[i]) / span, 0.0f, 1.0f) : 0.0f;
            origins[j] = bvh::offset_ray_origin(glm::mix(hair.hair.points[i], hair.hair.points[i + 1], f), n);
        }
        for (glm::vec3& d : dirs) {
            d = direction(rng);
            if (glm::dot(d, n) < 0.0f) d = -d;
        }
        for (const glm::vec3& d : dirs)
            for (const glm::vec3& o : origins) rays.push_back({o, kInf, d, static_cast<uint32_t>(s)});
    }
    return rays;
}

std::vector<BenchRay> random_rays(const scene::Mesh& mesh, uint32_t count) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    glm::vec3 lo(kInf), hi(-kInf);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 size = hi - lo;
    std::vector<BenchRay> rays;
    rays.reserve(count);
    for (uint32_t i = 0; i < count; ++i)
        rays.push_back({lo - 0.5f * size + 2.0f * size * glm::vec3(u(rng), u(rng), u(rng)), kInf, direction(rng)});
    return rays;
}

std::vector<BenchRay> furball_rays(uint32_t count) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<BenchRay> rays;
    rays.reserve(count);
    for (uint32_t i = 0; i < count; ++i) {
        const glm::vec3 o = 3.0f * direction(rng);
        const glm::vec3 target = 1.2f * std::cbrt(u(rng)) * direction(rng);
        rays.push_back({o, kInf, glm::normalize(target - o)});
    }
    return rays;
}

std::string bear_path() { return std::string(FURGATHER_SHARED_DATA) + "/bear/bear.obj"; }
std::string bear_groom_path() { return std::string(FURGATHER_SHARED_DATA) + "/bear/bear.tfx"; }

scene::PreparedHair furball_hair(const scene::Groom& fur) {
    const scene::HairInput in{&fur, nullptr, nullptr, 1};
    scene::PrepOptions keep;
    keep.min_points = 2; // the points the hair BVH holds, unrefined
    return scene::prepare_hair(std::span(&in, 1), scene::Occlusion{}, keep);
}

scene::PreparedHair bear_hair(const scene::Mesh& bear) {
    const scene::Groom groom = scene::load_tfx(bear_groom_path());
    const bvh::Bvh skin = bvh::build_triangle_bvh(bear);
    const scene::HairInput in{&groom, &bear, &skin, 1};
    return scene::prepare_hair(std::span(&in, 1), scene::Occlusion{});
}

} // namespace fg::bench
