#include "scene/procedural_groom.h"

#include "core/error.h"
#include "core/parallel_for.h"
#include "scene/groom_builder.h"
#include "scene/stable_math.h"
#include "scene/stable_random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fg::scene {
namespace {

// Streams keep the random numbers of one strand independent of each other.
enum Stream : uint64_t {
    kTriangle = 1,
    kBaryU,
    kBaryV,
    kLength,
    kCurlPhase,
    kClumpTriangle,
    kClumpBaryU,
    kClumpBaryV,
    kClumpLength,
};

constexpr uint64_t kClumpSalt = 0xc1u;

[[noreturn]] void bad(const std::string& what) { throw InputError("procedural groom: " + what); }

struct Root {
    glm::dvec3 position, normal, tangent, bitangent;
};

class SkinSampler {
public:
    explicit SkinSampler(const Mesh& skin) : skin_(skin) {
        cdf_.reserve(skin.triangles.size());
        double total = 0;
        for (const glm::uvec3 t : skin.triangles) {
            double area = 0;
            if (t.x < skin.positions.size() && t.y < skin.positions.size() &&
                t.z < skin.positions.size()) {
                const glm::dvec3 a = skin.positions[t.x], b = skin.positions[t.y],
                                 c = skin.positions[t.z];
                area = 0.5 * glm::length(glm::cross(b - a, c - a));
                if (!std::isfinite(area)) area = 0;
            }
            total += area;
            cdf_.push_back(total);
        }
        area_ = total;
    }

    double area() const { return area_; }

    Root sample(double u_tri, double u, double v) const {
        const double target = u_tri * area_;
        auto it = std::upper_bound(cdf_.begin(), cdf_.end(), target);
        std::size_t i = static_cast<std::size_t>(it - cdf_.begin());
        if (i >= cdf_.size()) i = cdf_.size() - 1;
        // Skip zero-area triangles that share the cumulative value (never pick one).
        while (i > 0 && cdf_[i] == cdf_[i - 1]) --i;
        const glm::uvec3 t = skin_.triangles[i];
        const glm::dvec3 p0 = skin_.positions[t.x], p1 = skin_.positions[t.y],
                         p2 = skin_.positions[t.z];
        // Uniform on the triangle: b = (1 - sqrt(u), sqrt(u) (1 - v), sqrt(u) v).
        const double su = std::sqrt(u);
        const double b0 = 1.0 - su, b1 = su * (1.0 - v), b2 = su * v;
        Root r;
        r.position = b0 * p0 + b1 * p1 + b2 * p2;
        const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
        glm::dvec3 n = face;
        if (skin_.normals.size() == skin_.positions.size()) {
            const glm::dvec3 interp = b0 * glm::dvec3(skin_.normals[t.x]) +
                                      b1 * glm::dvec3(skin_.normals[t.y]) +
                                      b2 * glm::dvec3(skin_.normals[t.z]);
            if (glm::dot(interp, interp) > 1e-12) n = interp;
        }
        r.normal = glm::normalize(n);
        glm::dvec3 e = p1 - p0;
        e -= glm::dot(e, r.normal) * r.normal;
        if (glm::dot(e, e) < 1e-24) e = p2 - p0 - glm::dot(p2 - p0, r.normal) * r.normal;
        r.tangent = glm::normalize(e);
        r.bitangent = glm::cross(r.normal, r.tangent);
        return r;
    }

private:
    const Mesh& skin_;
    std::vector<double> cdf_;
    double area_ = 0;
};

void check(const GrowParams& p) {
    auto finite_in = [](float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; };
    if (p.count > kMaxProceduralStrands)
        bad("count " + std::to_string(p.count) + " is more than " +
            std::to_string(kMaxProceduralStrands));
    if (p.count == 0 && !(std::isfinite(p.density) && p.density > 0))
        bad("needs a count or a positive density");
    if (!(std::isfinite(p.length) && p.length > 0)) bad("length must be finite and positive");
    if (!finite_in(p.length_variation, 0, 1)) bad("length_variation must be in [0, 1]");
    if (p.points < 2 || p.points > kMaxProceduralPoints)
        bad("points must be in [2, " + std::to_string(kMaxProceduralPoints) + "]");
    if (!finite_in(p.curl_radius, 0, std::numeric_limits<float>::max()))
        bad("curl radius must be finite and >= 0");
    if (!finite_in(p.curl_turns, 0, 1000)) bad("curl turns must be in [0, 1000]");
    if (!finite_in(p.gravity, 0, 100)) bad("gravity must be in [0, 100]");
    if (p.clump_count > kMaxClumps)
        bad("clump count must be at most " + std::to_string(kMaxClumps));
    if (!finite_in(p.clump_strength, 0, 1)) bad("clump strength must be in [0, 1]");
    if (!finite_in(p.root_radius, 0, std::numeric_limits<float>::max()) ||
        !finite_in(p.tip_radius, 0, std::numeric_limits<float>::max()))
        bad("radii must be finite and >= 0");
}

// The strand's centre line: straight along N, bent by gravity, `points` points over `length`.
void centre_line(const Root& r, double length, const GrowParams& p, std::vector<glm::dvec3>& out) {
    const glm::dvec3 down(0.0, -1.0, 0.0);
    const double step = length / static_cast<double>(p.points - 1);
    out.resize(p.points);
    out[0] = r.position;
    glm::dvec3 dir = r.normal;
    for (uint32_t j = 1; j < p.points; ++j) {
        const double s_mid = (static_cast<double>(j) - 0.5) / static_cast<double>(p.points - 1);
        const glm::dvec3 d = r.normal + static_cast<double>(p.gravity) * s_mid * down;
        // Where gravity exactly cancels N the direction keeps its last value.
        if (glm::dot(d, d) > 1e-18) dir = glm::normalize(d);
        out[j] = out[j - 1] + step * dir;
    }
}

} // namespace

uint64_t procedural_strand_count(const Mesh& skin, const GrowParams& p) {
    if (p.count > 0) return p.count;
    const double n = std::floor(p.density * SkinSampler(skin).area() + 0.5);
    return std::isfinite(n) && n < 1e18 ? static_cast<uint64_t>(n) : UINT64_MAX;
}

Groom grow_groom(const Mesh& skin, const GrowParams& p) {
    check(p);
    const SkinSampler sampler(skin);
    if (!(sampler.area() > 0)) bad("the skin '" + skin.source + "' has no area to grow on");
    const uint64_t count = procedural_strand_count(skin, p);
    if (count == 0 || count > kMaxProceduralStrands)
        bad("density " + std::to_string(p.density) + " over an area of " +
            std::to_string(sampler.area()) + " gives " +
            (count == UINT64_MAX ? std::string("too many") : std::to_string(count)) +
            " strands; it must give 1 to " + std::to_string(kMaxProceduralStrands));

    auto uniform = [&](uint64_t salt, uint64_t i, uint64_t stream) {
        return unit_double(hash3(p.seed ^ salt, i, stream));
    };
    auto strand_length = [&](double u) {
        return static_cast<double>(p.length) *
               (1.0 + static_cast<double>(p.length_variation) * (2.0 * u - 1.0));
    };

    // Clump guides: their own roots and centre lines, drawn from a salted stream.
    std::vector<Root> guide_roots;
    std::vector<std::vector<glm::dvec3>> guides;
    if (p.clump_count > 0 && p.clump_strength > 0) {
        for (uint32_t k = 0; k < p.clump_count; ++k) {
            guide_roots.push_back(sampler.sample(uniform(kClumpSalt, k, kClumpTriangle),
                                                 uniform(kClumpSalt, k, kClumpBaryU),
                                                 uniform(kClumpSalt, k, kClumpBaryV)));
            guides.emplace_back();
            centre_line(guide_roots.back(), strand_length(uniform(kClumpSalt, k, kClumpLength)), p,
                        guides.back());
        }
    }

    std::vector<float> radii(p.points);
    for (uint32_t j = 0; j < p.points; ++j) {
        const float s = static_cast<float>(j) / static_cast<float>(p.points - 1);
        radii[j] = p.root_radius + s * (p.tip_radius - p.root_radius);
    }
    const double two_pi = 6.283185307179586;
    // One strand's centre line from its own hashes.
    auto strand_line = [&](uint64_t i, std::vector<glm::dvec3>& line) {
        const Root r = sampler.sample(uniform(0, i, kTriangle), uniform(0, i, kBaryU),
                                      uniform(0, i, kBaryV));
        centre_line(r, strand_length(uniform(0, i, kLength)), p, line);

        if (!guides.empty()) {
            std::size_t nearest = 0;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k < guide_roots.size(); ++k) {
                const glm::dvec3 d = guide_roots[k].position - r.position;
                const double d2 = glm::dot(d, d);
                if (d2 < best) best = d2, nearest = k;
            }
            // The pull grows linearly from 0 at the root to clump_strength at the tip.
            for (uint32_t j = 1; j < p.points; ++j) {
                const double w = static_cast<double>(p.clump_strength) * static_cast<double>(j) /
                                 static_cast<double>(p.points - 1);
                line[j] += w * (guides[nearest][j] - line[j]);
            }
        }

        if (p.curl_radius > 0 && p.curl_turns > 0) {
            // A helix around the centre line in the root's tangent plane, shifted so the root
            // stays on the skin.
            const double phase = two_pi * uniform(0, i, kCurlPhase);
            const SinCos at_root = stable_sincos(phase);
            for (uint32_t j = 1; j < p.points; ++j) {
                const double s = static_cast<double>(j) / static_cast<double>(p.points - 1);
                const SinCos a = stable_sincos(two_pi * static_cast<double>(p.curl_turns) * s + phase);
                line[j] += static_cast<double>(p.curl_radius) *
                           ((a.cos - at_root.cos) * r.tangent + (a.sin - at_root.sin) * r.bitangent);
            }
        }
    };
    // Hence blocks of strands on all host threads, each into a slot of its own, then added in
    // order (a block: a few MB besides the groom).
    GroomBuilder builder("procedural");
    builder.reserve(static_cast<std::size_t>(count), static_cast<std::size_t>(count) * p.points);
    constexpr uint64_t kBlock = 1 << 16;
    std::vector<glm::vec3> block;
    for (uint64_t first = 0; first < count; first += kBlock) {
        const std::size_t in_block = static_cast<std::size_t>(std::min(kBlock, count - first));
        block.resize(in_block * p.points);
        parallel_for(in_block, [&](std::size_t k) {
            thread_local std::vector<glm::dvec3> line;
            strand_line(first + k, line);
            for (uint32_t j = 0; j < p.points; ++j) block[k * p.points + j] = glm::vec3(line[j]);
        }, 0, 512);
        for (std::size_t k = 0; k < in_block; ++k)
            builder.add_strand(std::span<const glm::vec3>(block.data() + k * p.points, p.points), radii);
    }
    return builder.finish();
}

} // namespace fg::scene
