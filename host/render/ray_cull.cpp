#include "render/ray_cull.h"

#include "core/parallel_for.h"

#include "bindings.h"
#include "ray_cull_layout.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace fg::render {

bvh::OriginHull ray_cull_origins(const HairArrays& hair, uint32_t strand, uint32_t range) {
    const glm::uvec4 info = hair.strands[strand];
    bvh::OriginHull hull;
    if (info.y < 2) return hull;
    // The GPU's point at s lies in a segment [j, j+1] with s_j <= s < s_{j+1} (or the last), at
    // t = (s - s_j) / (s_{j+1} - s_j), its s recomputed as mix(s_j, s_{j+1}, t); the shader picks
    // the range from that s. Float error moves s by a few 1e-7: the centreline between
    // s_lo - 1e-5 and s_hi + 1e-5 holds every point the range's mask is used for.
    constexpr double kSlack = 1e-5;
    const double s_lo = std::max(double(gpu::kRayCullMinS), double(range) / gpu::kRayCullRanges) - kSlack;
    const double s_hi = double(range + 1) / gpu::kRayCullRanges + kSlack;
    double extent = 0.0;
    for (uint32_t j = info.x; j + 1 < info.x + info.y; ++j) {
        const double sa = hair.frames[j].w, sb = hair.frames[j + 1].w;
        if (sb < s_lo || sa > s_hi) continue;
        const double t0 = sb > sa ? std::clamp((s_lo - sa) / (sb - sa), 0.0, 1.0) : 0.0;
        const double t1 = sb > sa ? std::clamp((s_hi - sa) / (sb - sa), 0.0, 1.0) : 1.0;
        const glm::dvec3 pa(glm::vec3(hair.points[j])), pb(glm::vec3(hair.points[j + 1]));
        for (const glm::dvec3 p : {pa + t0 * (pb - pa), pa + t1 * (pb - pa)}) {
            if (!std::isfinite(p.x + p.y + p.z)) return {};
            if (hull.points.empty() || hull.points.back() != p) hull.points.push_back(p);
            extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
        }
    }
    // offset_ray_origin moves a coordinate by at most 256 of its ulps (<= 3.05e-5 of it) or by
    // 1/65536 (1.53e-5) near 0; mix() of the centreline adds a few ulps more.
    hull.grow = 1e-4 * extent + 3e-5;
    return hull;
}

namespace {

// Masks that cull nothing (every bit set): where skin_cull_masks starts from.
std::vector<glm::uvec4> full_cull_masks(std::size_t strands) {
    return std::vector<glm::uvec4>(std::max<std::size_t>(strands, 1) * gpu::kRayCullTexels,
                                   glm::uvec4(0xffffffffu));
}

} // namespace

std::vector<glm::uvec4> skin_cull_masks(const HairArrays& hair, const scene::Mesh& skin, unsigned threads) {
    static_assert(gpu::kRayCullTexels == 2 * gpu::kRayCullRanges);
    static_assert(2 * 4 == std::tuple_size_v<bvh::DirectionMask>);
    std::vector<glm::uvec4> texels = full_cull_masks(hair.strand_count());
    const bvh::SkinSupport support(skin);
    const uint32_t strands = uint32_t(hair.strand_count());
    // Each strand writes its own texels: the same masks on any thread count.
    parallel_for(strands, [&](std::size_t s) {
        for (uint32_t r = 0; r < gpu::kRayCullRanges; ++r) {
            const bvh::OriginHull origins = ray_cull_origins(hair, uint32_t(s), r);
            if (origins.points.empty()) continue; // stays full
            const bvh::DirectionMask m = support.mask(origins);
            const std::size_t t = (s * gpu::kRayCullRanges + r) * 2;
            texels[t] = glm::uvec4(m[0], m[1], m[2], m[3]);
            texels[t + 1] = glm::uvec4(m[4], m[5], m[6], m[7]);
        }
    }, threads, 1024);
    return texels;
}

vk::TexelBuffer upload_ray_cull(vk::Context& ctx, const std::vector<glm::uvec4>& texels) {
    return vk::TexelBuffer::create(ctx, std::span<const glm::uvec4>(texels), gpu::texel_format(gpu::kBindingRayCull),
                                   "ray cull masks");
}

} // namespace fg::render
