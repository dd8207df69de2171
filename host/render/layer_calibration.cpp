#include "render/layer_calibration.h"

#include "bvh/segment_bvh.h"
#include "bvh/traverse.h"
#include "core/parallel_for.h"
#include "render/scene_upload.h"
#include "render_layout.h"
#include "scene/mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace fg::render {
namespace {

constexpr uint32_t kH = gpu::kCalibrationHeights, kC = gpu::kCalibrationCosines;

// Bin centres: height (k + 0.5) / kH, mu -1 + (j + 0.5) * 2 / kC.
uint32_t height_bin(double h) { return std::min(kH - 1, uint32_t(std::clamp(h, 0.0, 1.0) * kH)); }
uint32_t cosine_bin(double mu) { return std::min(kC - 1, uint32_t(std::clamp((mu + 1.0) * 0.5, 0.0, 1.0) * kC)); }

struct Entry {
    glm::dvec3 diag; // S diagonal
    glm::dvec3 off;  // S off-diagonal
    double a;        // A
};
Entry entry(const OcclusionDensity& d, uint32_t strand, uint32_t k) {
    const std::size_t base = (std::size_t(strand) * gpu::kLayerHeights + k) * gpu::kLayerEntryTexels;
    const glm::vec4 t0 = d.strand_texels[base], t1 = d.strand_texels[base + 1];
    return {glm::dvec3(t0), glm::dvec3(t1), double(t0.w)};
}
double form(const Entry& e, const glm::dvec3& w) {
    const double q = glm::dot(e.diag, w * w) + 2.0 * (e.off.x * w.x * w.y + e.off.y * w.x * w.z + e.off.z * w.y * w.z);
    return e.a * std::sqrt(std::max(q, 0.0));
}

// Omega with mean exp(-Omega tau_i) = visible, in [lowest, 16]: the mean falls with Omega.
double solve_omega(const std::vector<double>& taus, double visible, double lowest) {
    auto mean_t = [&](double omega) {
        double s = 0;
        for (double t : taus) s += std::exp(-omega * t);
        return s / double(taus.size());
    };
    double lo = std::log(lowest), hi = std::log(16.0);
    if (mean_t(std::exp(lo)) <= visible) return std::exp(lo);
    if (mean_t(std::exp(hi)) >= visible) return std::exp(hi);
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (mean_t(std::exp(mid)) > visible ? lo : hi) = mid;
    }
    return std::exp(0.5 * (lo + hi));
}

} // namespace

double layer_area_crossed(const OcclusionDensity& d, uint32_t strand, double h, const glm::dvec3& w, double mu) {
    const double x = std::clamp(h, 0.0, 1.0) * double(gpu::kLayerHeights - 1);
    const uint32_t k = std::min(uint32_t(x), gpu::kLayerHeights - 2);
    const double f = x - double(k);
    const Entry e0 = entry(d, strand, k), e1 = entry(d, strand, k + 1);
    const Entry above{glm::mix(e0.diag, e1.diag, f), glm::mix(e0.off, e1.off, f), e0.a + (e1.a - e0.a) * f};
    const double up = form(above, w);
    return mu > 0.0 ? up : std::max(form(entry(d, strand, 0), w) - up, 0.0);
}

std::vector<glm::vec2> LayerCalibration::texels() const {
    std::vector<glm::vec2> t;
    for (uint32_t k = 0; k + 1 < kH; ++k)
        for (uint32_t j = 0; j < kC; ++j) t.emplace_back(omega[k * kC + j], omega[(k + 1) * kC + j]);
    return t;
}

LayerCalibration calibrate_layer(const HairArrays& hair, const scene::Groom& groom,
                                 const bvh::Bvh& hair_bvh, CalibratedLayer layer,
                                 const scene::Mesh* skin, const bvh::Bvh* skin_bvh,
                                 const CalibrationOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    LayerCalibration cal;
    cal.omega.assign(kH * kC, 1.0f);
    cal.rays.assign(kH * kC, 0);
    cal.traced_visible.assign(kH * kC, 0.0f);
    cal.layer_visible.assign(kH * kC, 0.0f);
    const uint32_t n = uint32_t(hair.strand_count());
    const auto* column_ref = std::get_if<std::reference_wrapper<const OcclusionDensity>>(&layer);
    const auto* grid_ref = std::get_if<std::reference_wrapper<const OcclusionGrid>>(&layer);
    const OcclusionDensity* column = column_ref ? &column_ref->get() : nullptr;
    const OcclusionGrid* grid = grid_ref ? &grid_ref->get() : nullptr;
    if (n == 0 || (column && column->strand_texels.size() <
                                 std::size_t(n) * gpu::kLayerHeights * gpu::kLayerEntryTexels))
        return cal;
    const std::vector<uint32_t> strand_of = bvh::strand_of_points(groom);

    std::vector<std::vector<double>> taus(kH * kC);
    std::vector<double> visible(kH * kC, 0.0);
    std::mt19937_64 rng(options.seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    // The points a camera sees: first hits of rays from outside the groom's bounding sphere
    // toward points inside its box, from every side. (A point seen is one whose way out toward
    // the viewer is clear: its neighbourhood is sparser than a random point's at its height,
    // which a calibration from random points on the strands misses: measured 15% too dark.)
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const glm::vec4& p : hair.points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        lo = glm::min(lo, glm::dvec3(glm::vec3(p)));
        hi = glm::max(hi, glm::dvec3(glm::vec3(p)));
    }
    if (!(lo.x <= hi.x)) return cal;
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double reach = 0.5 * glm::length(hi - lo) * 1.01 + 1e-30;
    // The points and directions in the random sequence's order (a point's acceptance decides
    // how many numbers it takes, so this part is serial), then the rays from them on threads,
    // each into its own slot, summed per bin in the same order: the same bits on any thread
    // count as a serial loop.
    struct Origin {
        glm::dvec3 pos, n_o;
        double h;
        uint32_t strand;
    };
    std::vector<Origin> origins;
    std::vector<glm::dvec3> dirs; // options.directions per origin
    origins.reserve(options.points);
    dirs.reserve(std::size_t(options.points) * options.directions);
    for (uint32_t p = 0, attempts = 0; p < options.points && attempts < 8 * options.points; ++attempts) {
        const double z0 = 2.0 * u01(rng) - 1.0, phi0 = 2.0 * std::numbers::pi * u01(rng);
        const double r0 = std::sqrt(std::max(0.0, 1.0 - z0 * z0));
        const glm::dvec3 from = centre + reach * glm::dvec3(r0 * std::cos(phi0), r0 * std::sin(phi0), z0);
        const glm::dvec3 to = lo + (hi - lo) * glm::dvec3(u01(rng), u01(rng), u01(rng));
        const bvh::SegmentHit hit =
            bvh::closest_hit(hair_bvh, groom, strand_of, bvh::Ray{glm::vec3(from), glm::vec3(to - from)});
        if (!hit.hit()) continue;
        if (skin && skin_bvh) { // hair behind the skin is not seen
            const bvh::TriangleHit sh = bvh::closest_hit(*skin_bvh, *skin, bvh::Ray{glm::vec3(from), glm::vec3(to - from)});
            if (sh.hit() && sh.t < hit.t) continue;
        }
        ++p;
        const uint32_t s = hit.strand, i = hit.segment;
        const double t = std::clamp(double(hit.s), 0.0, 1.0);
        const glm::dvec3 pos = glm::mix(glm::dvec3(glm::vec3(hair.points[i])), glm::dvec3(glm::vec3(hair.points[i + 1])), t);
        const double h = double(hair.tangents[i].w) + (double(hair.tangents[i + 1].w) - double(hair.tangents[i].w)) * t;
        origins.push_back({pos, glm::dvec3(glm::vec3(hair.strand_normals[s])), h, s});
        for (uint32_t r = 0; r < options.directions; ++r) {
            const double z = 2.0 * u01(rng) - 1.0, phi = 2.0 * std::numbers::pi * u01(rng);
            const double rr = std::sqrt(std::max(0.0, 1.0 - z * z));
            dirs.emplace_back(rr * std::cos(phi), rr * std::sin(phi), z);
        }
    }
    cal.points_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    struct Traced {
        double tau;
        uint32_t bin; // kH * kC: the skin blocks the ray, left out
        bool visible;
    };
    std::vector<Traced> traced(dirs.size());
    parallel_for(dirs.size(), [&](std::size_t r) {
        const Origin& o = origins[r / options.directions];
        const glm::dvec3 w = dirs[r];
        const bvh::Ray ray{glm::vec3(o.pos), glm::vec3(w)};
        if (skin && skin_bvh && bvh::any_hit(*skin_bvh, *skin, ray)) {
            traced[r] = {0.0, kH * kC, false};
            return;
        }
        const double mu = glm::dot(w, o.n_o);
        // The hybrid: a ray blocked within the near range counts as blocked in the layer's mean
        // too; the others carry the layer's depth beyond it (CalibrationOptions::near_height).
        // A ray the whole path leaves clear is clear over the near range too: that one is traced
        // only for the rays something blocks.
        const double near = options.near_height;
        const bool clear = !bvh::any_hit(hair_bvh, groom, strand_of, ray, o.strand);
        const bool near_blocked =
            near > 0 && !clear &&
            bvh::any_hit(hair_bvh, groom, strand_of, bvh::Ray{ray.origin, ray.dir, options.near_distance}, o.strand);
        const double tau =
            near_blocked  ? std::numeric_limits<double>::infinity()
            : grid        ? double(grid_depth(*grid, glm::vec3(o.pos), glm::vec3(w), options.near_distance))
                          : layer_area_crossed(*column, o.strand, o.h + mu * near, w, mu) /
                                std::max(std::abs(mu), 1e-6);
        traced[r] = {tau, height_bin(o.h) * kC + cosine_bin(mu), clear};
    }, options.threads, 64);
    for (const Traced& t : traced) {
        if (t.bin >= kH * kC) continue;
        taus[t.bin].push_back(t.tau);
        visible[t.bin] += t.visible ? 1.0 : 0.0;
        ++cal.traced;
    }
    // A bin decides with enough rays for its mean visibility to within a few percent; others
    // (mostly toward the skin, whose rays it blocks) take the nearest decided bin, in height
    // first, then in mu (1 if none).
    constexpr uint32_t kMinRays = 200;
    std::vector<bool> decided(kH * kC, false);
    for (uint32_t b = 0; b < kH * kC; ++b) {
        if (taus[b].size() < kMinRays) continue;
        // Grazing rays' slab depth grows without bound as mu -> 0 while a curved or narrow
        // groom's path does not (a ray leaves the mohawk's crest or Sintel's shell through its
        // side): Omega there may need to go far below 1/16, for the whole path as for the
        // hybrid's far part (at 1/16 the mohawk with children clamped in 11 of 32 bins and
        // rendered at 0.68 of the truth's mean).
        const double seen = visible[b] / double(taus[b].size()); // the traced mean visibility
        cal.omega[b] = float(solve_omega(taus[b], seen, 1.0 / 4096.0));
        cal.rays[b] = uint32_t(taus[b].size());
        cal.traced_visible[b] = float(seen);
        double layer_sum = 0;
        for (double t : taus[b]) layer_sum += std::exp(-double(cal.omega[b]) * t);
        cal.layer_visible[b] = float(layer_sum / double(taus[b].size()));
        decided[b] = true;
    }
    for (uint32_t k = 0; k < kH; ++k)
        for (uint32_t j = 0; j < kC; ++j) {
            if (decided[k * kC + j]) continue;
            int best = -1, best_d = 1 << 30;
            for (uint32_t k2 = 0; k2 < kH; ++k2)
                for (uint32_t j2 = 0; j2 < kC; ++j2) {
                    const int dist = std::abs(int(j2) - int(j)) * 16 + std::abs(int(k2) - int(k));
                    if (decided[k2 * kC + j2] && dist < best_d) { best_d = dist; best = int(k2 * kC + j2); }
                }
            if (best >= 0) cal.omega[k * kC + j] = cal.omega[std::size_t(best)];
        }
    cal.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return cal;
}

} // namespace fg::render
