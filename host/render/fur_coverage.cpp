#include "render/fur_coverage.h"

#include "core/finite.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>

namespace fg::render {
namespace {


// Roots hashed into cubes of side R: a root within R of a point is in one of its 27 cubes.
class RootGrid {
public:
    RootGrid(std::span<const glm::vec3> roots, double r) : r_(r) {
        lo_ = glm::dvec3(std::numeric_limits<double>::infinity());
        for (const glm::vec3& p : roots)
            if (finite(p)) lo_ = glm::min(lo_, glm::dvec3(p));
        for (const glm::vec3& p : roots)
            if (finite(p)) cells_[key(cell(p))].push_back(glm::dvec3(p));
    }

    uint32_t count_within(const glm::vec3& v) const {
        if (!finite(v)) return 0;
        const glm::i64vec3 c = cell(v);
        const glm::dvec3 q(v);
        const double r2 = r_ * r_;
        uint32_t n = 0;
        for (int64_t dz = -1; dz <= 1; ++dz)
            for (int64_t dy = -1; dy <= 1; ++dy)
                for (int64_t dx = -1; dx <= 1; ++dx) {
                    auto it = cells_.find(key(c + glm::i64vec3(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (const glm::dvec3& p : it->second) {
                        const glm::dvec3 d = p - q;
                        if (glm::dot(d, d) <= r2) ++n;
                    }
                }
        return n;
    }

private:
    // Cell coordinates clamped to 21 bits: monotone, so neighbours stay neighbours; only cells
    // beyond 2^20 R of the roots merge, and their members are still tested by distance.
    static constexpr int64_t kLimit = (int64_t(1) << 20) - 2;
    glm::i64vec3 cell(const glm::vec3& p) const {
        const glm::dvec3 c = glm::floor((glm::dvec3(p) - lo_) / r_);
        return glm::i64vec3(glm::clamp(c, glm::dvec3(double(-kLimit)), glm::dvec3(double(kLimit))));
    }
    static uint64_t key(const glm::i64vec3& c) {
        auto u = [](int64_t x) { return uint64_t(x + (int64_t(1) << 20)) & 0x1fffffu; };
        return u(c.x) | (u(c.y) << 21) | (u(c.z) << 42);
    }

    double r_;
    glm::dvec3 lo_;
    std::unordered_map<uint64_t, std::vector<glm::dvec3>> cells_;
};

std::vector<uint32_t> counts_within(const scene::Mesh& skin, std::span<const glm::vec3> roots, double r) {
    const RootGrid grid(roots, r);
    std::vector<uint32_t> n(skin.positions.size());
    for (std::size_t i = 0; i < n.size(); ++i) n[i] = grid.count_within(skin.positions[i]);
    return n;
}

// Median of the non-zero counts (0 when every count is 0).
double typical_count(const std::vector<uint32_t>& counts) {
    std::vector<uint32_t> nz;
    for (uint32_t c : counts)
        if (c > 0) nz.push_back(c);
    if (nz.empty()) return 0.0;
    auto mid = nz.begin() + std::ptrdiff_t(nz.size() / 2);
    std::nth_element(nz.begin(), mid, nz.end());
    return double(*mid);
}

double skin_area(const scene::Mesh& skin) {
    double a = 0.0;
    for (const glm::uvec3& t : skin.triangles) {
        const glm::dvec3 p0(skin.positions[t.x]), p1(skin.positions[t.y]), p2(skin.positions[t.z]);
        const double ta = 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
        if (std::isfinite(ta)) a += ta;
    }
    return a;
}

} // namespace

FurCoverage fur_coverage(const scene::Mesh& skin, std::span<const glm::vec3> roots) {
    FurCoverage out;
    out.vertex.assign(skin.positions.size(), 0.0f);
    const std::size_t finite_roots =
        std::size_t(std::count_if(roots.begin(), roots.end(), [](const glm::vec3& p) { return finite(p); }));
    if (finite_roots == 0 || skin.positions.empty()) return out;

    // First R: kTypicalRoots on average if the roots covered the whole skin.
    const double r0 = std::sqrt(kTypicalRoots * skin_area(skin) / (std::numbers::pi * double(finite_roots)));
    if (!(r0 > 0.0) || !std::isfinite(r0)) { // no area to measure by: the layer everywhere
        out.vertex.assign(skin.positions.size(), 1.0f);
        return out;
    }
    // Then to the density where the roots are: on a surface a count grows with R^2. Roots that
    // grow on part of the skin only are denser than r0 assumed, so R mostly shrinks; it may
    // grow a little (to 1.5 r0) where the median count falls short at open edges or by chance,
    // never more: r0 already spreads the roots over all of the skin.
    double r = r0;
    std::vector<uint32_t> counts = counts_within(skin, roots, r);
    double typical = typical_count(counts);
    for (int round = 0; round < 4 && typical > 0.0; ++round) {
        const double ratio = kTypicalRoots / typical;
        if (ratio > 0.8 && ratio < 1.25) break;
        const double next = std::clamp(r * std::sqrt(ratio), r0 / 64.0, 1.5 * r0);
        if (next == r) break;
        r = next;
        counts = counts_within(skin, roots, r);
        typical = typical_count(counts);
    }
    out.radius = r;
    out.typical = typical;
    if (typical <= 0.0) return out; // no root near any vertex: bare skin
    for (std::size_t i = 0; i < counts.size(); ++i)
        out.vertex[i] = float(std::min(1.0, double(counts[i]) / (0.5 * typical)));
    return out;
}

} // namespace fg::render
