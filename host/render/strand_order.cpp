#include "render/strand_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fg::render {
namespace {

// The 21 low bits of v, two zero bits after each.
uint64_t spread_bits(uint64_t v) {
    v &= 0x1fffffu;
    v = (v | v << 32) & 0x1f00000000ffffull;
    v = (v | v << 16) & 0x1f0000ff0000ffull;
    v = (v | v << 8) & 0x100f00f00f00f00full;
    v = (v | v << 4) & 0x10c30c30c30c30c3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
}

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

} // namespace

std::vector<uint32_t> spatial_strand_order(const StrandGeometryView& hair) {
    const std::size_t strands = hair.strand_offsets.empty() ? 0 : hair.strand_offsets.size() - 1;
    std::vector<uint32_t> order(strands);
    std::iota(order.begin(), order.end(), 0u);
    auto root = [&](std::size_t i, glm::vec3& p) {
        if (hair.strand_offsets[i] >= hair.strand_offsets[i + 1]) return false;
        p = glm::vec3(hair.points[hair.strand_offsets[i]]);
        return finite(p);
    };
    glm::vec3 lo(INFINITY), hi(-INFINITY), p;
    for (std::size_t i = 0; i < strands; ++i)
        if (root(i, p)) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::vec3 scale = float((1u << 21) - 1) / glm::max(hi - lo, glm::vec3(1e-30f));
    constexpr uint64_t kLast = ~uint64_t{0}; // above every 63-bit code
    std::vector<uint64_t> code(strands, kLast);
    for (std::size_t i = 0; i < strands; ++i) {
        if (!root(i, p)) continue;
        const glm::vec3 q = glm::clamp((p - lo) * scale, glm::vec3(0.0f), glm::vec3(float((1u << 21) - 1)));
        code[i] = spread_bits(uint64_t(q.x)) | spread_bits(uint64_t(q.y)) << 1 | spread_bits(uint64_t(q.z)) << 2;
    }
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return code[a] < code[b]; });
    return order;
}

} // namespace fg::render
