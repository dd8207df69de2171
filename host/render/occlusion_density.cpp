#include "render/occlusion_density.h"

#include "core/finite.h"
#include "core/parallel_for.h"
#include "render_layout.h"
#include "scene/mesh.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace fg::render {
namespace {

constexpr uint32_t kHeights = gpu::kLayerHeights;

// One column's additive sums at every table height: A = sum l d, S = sum l d (I - t t^T)
// (xx, yy, zz, xy, xz, yz), over the part of the fur above the height.
struct Column {
    std::array<std::array<double, 7>, kHeights> e{};
    void add(const std::array<std::array<float, 7>, kHeights>& o, double weight) {
        // One flat run of kHeights * 7 (the compiler vectorizes it; each sum's order unchanged).
        static_assert(sizeof(e) == kHeights * 7 * sizeof(double) && sizeof(o) == kHeights * 7 * sizeof(float));
        double* dst = e[0].data();
        const float* src = o[0].data();
        for (uint32_t c = 0; c < kHeights * 7; ++c) dst[c] += weight * double(src[c]);
    }
};
using OwnColumn = std::array<std::array<float, 7>, kHeights>;


// A strand's own sums. Entry 0 holds all of it; entry k the parts above k / (kHeights - 1),
// each segment's height taken linear between its points.
OwnColumn own_column(const HairArrays& hair, uint32_t strand) {
    OwnColumn col{};
    const uint32_t first = hair.strands[strand].x, count = hair.strands[strand].y;
    for (uint32_t i = first; i + 1 < first + count; ++i) {
        const glm::vec3 pa(hair.points[i]), pb(hair.points[i + 1]);
        const glm::vec3 d = pb - pa;
        const float l = glm::length(d);
        if (!(l > 0.0f) || !std::isfinite(l)) continue;
        const glm::vec3 t = d / l;
        const float ld = l * (hair.points[i].w + hair.points[i + 1].w); // length x mean diameter
        if (!(ld > 0.0f) || !std::isfinite(ld)) continue;
        const float s[7] = {ld,
                            ld * (1.0f - t.x * t.x), ld * (1.0f - t.y * t.y), ld * (1.0f - t.z * t.z),
                            -ld * t.x * t.y,          -ld * t.x * t.z,          -ld * t.y * t.z};
        const float ha = hair.tangents[i].w, hb = hair.tangents[i + 1].w;
        const float lo = std::min(ha, hb), hi = std::max(ha, hb);
        for (uint32_t k = 0; k < kHeights; ++k) {
            const float z = float(k) / float(kHeights - 1);
            float f = 1.0f;
            if (k > 0) f = hi <= z ? 0.0f : lo >= z ? 1.0f : (hi - z) / (hi - lo);
            if (f == 0.0f) break; // higher entries see even less of it
            for (int c = 0; c < 7; ++c) col[k][c] += f * s[c];
        }
    }
    return col;
}

// Roots hashed into cubes of side r: those within r of a point lie in its 27 cubes. A cube's
// roots are contiguous (`order`: root indices sorted by cube), so a query reads memory in runs
// and callers can keep per-root data in the same order (index `slot` below).
class RootGrid {
public:
    RootGrid(const std::vector<glm::vec3>& roots, double r) : r_(r) {
        std::vector<std::pair<uint64_t, uint32_t>> keyed;
        for (uint32_t i = 0; i < roots.size(); ++i)
            if (finite(roots[i])) keyed.emplace_back(key(roots[i]), i);
        std::sort(keyed.begin(), keyed.end());
        for (std::size_t k = 0; k < keyed.size(); ++k) {
            if (k == 0 || keyed[k].first != keyed[k - 1].first) cells_[keyed[k].first] = {uint32_t(k), uint32_t(k)};
            ++cells_[keyed[k].first].second;
            order.push_back(keyed[k].second);
            sorted_.push_back(roots[keyed[k].second]);
        }
    }
    std::vector<uint32_t> order; // slot -> root index
    // f(slot, (distance / r)^2) for every root within r of p.
    template <class F> void within(const glm::vec3& p, F&& f) const {
        if (!finite(p)) return;
        const glm::dvec3 c = glm::floor(glm::dvec3(p) / r_);
        const glm::vec3 pf = p;
        const float inv_r2 = float(1.0 / (r_ * r_));
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    auto it = cells_.find(key(c + glm::dvec3(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (uint32_t slot = it->second.first; slot < it->second.second; ++slot) {
                        const glm::vec3 v = sorted_[slot] - pf;
                        const float q = glm::dot(v, v) * inv_r2;
                        if (q <= 1.0f) f(slot, double(q));
                    }
                }
    }

private:
    uint64_t key(const glm::vec3& p) const { return key(glm::floor(glm::dvec3(p) / r_)); }
    static uint64_t key(const glm::dvec3& c) {
        auto u = [](double x) {
            return uint64_t(int64_t(std::clamp(x, -1048574.0, 1048574.0)) + (int64_t(1) << 20)) & 0x1fffffu;
        };
        return u(c.x) | (u(c.y) << 21) | (u(c.z) << 42);
    }
    double r_;
    std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> cells_; // key -> slots [first, end)
    std::vector<glm::vec3> sorted_;
};

// A strand's column: the own sums of the roots within R of its root (itself left out), each
// weighted 1 - (r / R)^2; the bake's inner loop. Also built for AVX2 where the CPU has it: the
// same multiplies and adds in the same order (AVX2 brings no fused multiply-add), so the same
// bits as the default build.
__attribute__((target_clones("avx2", "default"))) Column neighbour_column(const RootGrid& grid,
                                                                          const std::vector<OwnColumn>& own,
                                                                          const glm::vec3& root, std::size_t slot) {
    Column col;
    grid.within(root, [&](uint32_t other, double q) {
        if (other != slot) col.add(own[other], 1.0 - q);
    });
    return col;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

// R with about kLayerNeighbours roots within it around a typical root: from the roots' spread
// (over the skin's area, or the roots' bounding box without one), then corrected by the
// median count over up to 2048 roots (a count grows as R^2 on a surface).
double neighbourhood_radius(const std::vector<glm::vec3>& roots, const scene::Mesh* skin) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const glm::vec3& p : roots)
        if (finite(p)) { lo = glm::min(lo, glm::dvec3(p)); hi = glm::max(hi, glm::dvec3(p)); }
    if (!(lo.x <= hi.x)) return 0.0;
    double area = 0.0;
    if (skin)
        for (const glm::uvec3& t : skin->triangles) {
            const glm::dvec3 a(skin->positions[t.x]), b(skin->positions[t.y]), c(skin->positions[t.z]);
            const double ta = 0.5 * glm::length(glm::cross(b - a, c - a));
            if (std::isfinite(ta)) area += ta;
        }
    if (!(area > 0.0)) {
        glm::dvec3 e = hi - lo;
        std::sort(&e.x, &e.x + 3);
        area = std::max(e.y * e.z, e.z * e.z * 1e-6);
    }
    const double n = double(roots.size());
    double r = std::sqrt(kLayerNeighbours * area / (std::numbers::pi * n));
    if (!(r > 0.0) || !std::isfinite(r)) return 0.0;
    const uint32_t stride = std::max<uint32_t>(1, uint32_t(roots.size() / 2048));
    for (int round = 0; round < 6; ++round) {
        const RootGrid grid(roots, r);
        std::vector<double> counts;
        for (uint32_t i = 0; i < roots.size(); i += stride) {
            double c = 0;
            grid.within(roots[i], [&](uint32_t, double) { c += 1; });
            counts.push_back(c);
        }
        const double typical = median(counts);
        if (typical <= 0.0) break;
        const double ratio = kLayerNeighbours / typical;
        if (ratio > 0.85 && ratio < 1.18) break;
        r *= std::clamp(std::sqrt(ratio), 0.25, 2.0);
    }
    return r;
}

// A column's table entry: A per unit area and the l d-weighted mean of I - t t^T, so the
// projected area is A sqrt(w^T S w) = A sqrt(mean sin^2), and both parts are linear in height
// for straight strands (their product is not: interpolating it would overestimate).
void put_entry(std::vector<glm::vec4>& out, const std::array<double, 7>& e, double inv_area) {
    const double a = e[0] * inv_area, m = e[0] > 0.0 ? 1.0 / e[0] : 0.0;
    out.emplace_back(float(m * e[1]), float(m * e[2]), float(m * e[3]), float(a));
    out.emplace_back(float(m * e[4]), float(m * e[5]), float(m * e[6]), 0.0f);
}

std::vector<glm::vec3> roots_of(const HairArrays& hair) {
    std::vector<glm::vec3> roots(hair.strand_count());
    for (std::size_t s = 0; s < roots.size(); ++s) roots[s] = glm::vec3(hair.points[hair.strands[s].x]);
    return roots;
}

} // namespace

double layer_neighbourhood_radius(const HairArrays& hair, const scene::Mesh* skin) {
    return hair.strand_count() > 0 ? neighbourhood_radius(roots_of(hair), skin) : 0.0;
}

OcclusionDensity bake_occlusion_density(const HairArrays& hair, const scene::Mesh* skin, unsigned threads) {
    const auto start = std::chrono::steady_clock::now();
    OcclusionDensity out;
    const uint32_t n = uint32_t(hair.strand_count());
    const std::vector<glm::vec3> roots = roots_of(hair);
    out.radius = n > 0 ? neighbourhood_radius(roots, skin) : 0.0;
    // Neighbours weigh 1 - (r / R)^2 (smooth in the root positions, less noisy than a disc's
    // count); the weight integrates to pi R^2 / 2 over the disc.
    const double inv_area = out.radius > 0.0 ? 2.0 / (std::numbers::pi * out.radius * out.radius) : 0.0;


    std::vector<double> depths;
    if (out.radius > 0.0) {
        // Every strand's and every skin corner's column on its own: threads over them, each
        // summing its neighbours in the same order as alone (the same bits on any thread count).
        const RootGrid grid(roots, out.radius);
        std::vector<OwnColumn> own(grid.order.size()); // by slot
        parallel_for(own.size(), [&](std::size_t slot) { own[slot] = own_column(hair, grid.order[slot]); }, threads);
        out.strand_texels.assign(std::size_t(n) * kHeights * gpu::kLayerEntryTexels, glm::vec4(0.0f));
        depths.assign(own.size(), 0.0);
        parallel_for(own.size(), [&](std::size_t slot) { // in slot order: neighbours are near
            const uint32_t s = grid.order[slot];
            const Column col = neighbour_column(grid, own, roots[s], slot);
            std::vector<glm::vec4> entries;
            entries.reserve(kHeights * gpu::kLayerEntryTexels);
            for (uint32_t k = 0; k < kHeights; ++k) put_entry(entries, col.e[k], inv_area);
            std::copy(entries.begin(), entries.end(),
                      out.strand_texels.begin() + std::ptrdiff_t(std::size_t(s) * kHeights * gpu::kLayerEntryTexels));
            depths[slot] = col.e[0][0] * inv_area;
        }, threads);
        if (skin) {
            std::vector<Column> vertex(skin->positions.size());
            parallel_for(vertex.size(), [&](std::size_t v) {
                grid.within(skin->positions[v], [&](uint32_t other, double q) {
                    for (int c = 0; c < 7; ++c) vertex[v].e[0][c] += (1.0 - q) * own[other][0][c];
                });
            }, threads);
            out.skin_texels.reserve(skin->triangles.size() * 3 * gpu::kLayerEntryTexels);
            for (const glm::uvec3& t : skin->triangles)
                for (uint32_t v : {t.x, t.y, t.z})
                    put_entry(out.skin_texels, v < vertex.size() ? vertex[v].e[0] : std::array<double, 7>{},
                              inv_area);
        }
    }
    // No neighbourhood to measure (no strands, or roots all in one point): no fur layer.
    out.strand_texels.resize(std::size_t(n) * kHeights * gpu::kLayerEntryTexels, glm::vec4(0.0f));
    if (skin) out.skin_texels.resize(skin->triangles.size() * 3 * gpu::kLayerEntryTexels, glm::vec4(0.0f));
    out.median_depth = median(std::move(depths));
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

} // namespace fg::render
