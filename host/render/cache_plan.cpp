#include "render/cache_plan.h"

#include "core/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fg::render {

CacheLevel cache_level(float screen_length_px, float density_px, float n_min, float n_max) {
    const float n = std::clamp(screen_length_px / density_px, n_min, n_max);
    const float l = std::log2(n);
    const float fl = std::floor(l);
    CacheLevel level;
    level.n = 2u << static_cast<uint32_t>(fl); // 2^(floor(l) + 1)
    level.f = l - fl;
    return level;
}

StrandScreenExtent strand_screen_extent(std::span<const glm::vec4> points, const Camera& camera,
                                        float near_depth) {
    StrandScreenExtent out;
    glm::vec2 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        glm::vec3 a = glm::vec3(points[i]), b = glm::vec3(points[i + 1]);
        const float za = glm::dot(a - camera.eye, camera.forward);
        const float zb = glm::dot(b - camera.eye, camera.forward);
        if (za <= near_depth && zb <= near_depth) continue;
        // Clip the segment to the near plane so its projection stays finite.
        if (za <= near_depth) a += (b - a) * ((near_depth - za) / (zb - za) * 1.0001f);
        if (zb <= near_depth) b += (a - b) * ((near_depth - zb) / (za - zb) * 1.0001f);
        const auto pa = camera.project(a, near_depth);
        const auto pb = camera.project(b, near_depth);
        if (!pa || !pb) continue;
        out.length_px += glm::length(pb->pixel - pa->pixel);
        const float ra = points[i].w * camera.pixels_per_unit(pa->depth) + 1.0f;
        const float rb = points[i + 1].w * camera.pixels_per_unit(pb->depth) + 1.0f;
        lo = glm::min(lo, glm::min(pa->pixel - ra, pb->pixel - rb));
        hi = glm::max(hi, glm::max(pa->pixel + ra, pb->pixel + rb));
    }
    out.on_screen = hi.x >= 0.0f && hi.y >= 0.0f && lo.x <= float(camera.width) &&
                    lo.y <= float(camera.height);
    return out;
}

CachePlan plan_cache(const StrandGeometryView& hair, const Camera& camera, float near_depth,
                     const CacheSettings& settings, std::span<const uint32_t> tile_order) {
    const std::size_t strands = hair.strand_offsets.empty() ? 0 : hair.strand_offsets.size() - 1;
    CachePlan plan;
    plan.strands.resize(strands);
    std::vector<CacheLevel> diffuse(strands), specular(strands);
    std::vector<StrandScreenExtent> extent(strands);
    // The projections on every thread (each strand's own outputs), the sums in strand order after,
    // so the plan is the same bits on any thread count. Most of a frame's host work besides the
    // uploads: Figure 1's took 35-37 ms on one thread.
    parallel_for(strands, [&](std::size_t i) {
        const auto pts = hair.points.subspan(hair.strand_offsets[i],
                                             hair.strand_offsets[i + 1] - hair.strand_offsets[i]);
        extent[i] = strand_screen_extent(pts, camera, near_depth);
        if (!extent[i].on_screen) return;
        diffuse[i] = cache_level(extent[i].length_px, settings.diffuse_density_px, settings.min_points,
                                 settings.max_points);
        specular[i] = cache_level(extent[i].length_px, settings.specular_density_px, settings.min_points,
                                  settings.max_points);
    }, 0, 1024);
    double length_sum = 0.0;
    for (std::size_t i = 0; i < strands; ++i) {
        if (!extent[i].on_screen) {
            ++plan.culled_strands;
            continue;
        }
        length_sum += extent[i].length_px;
        plan.diffuse_entries += diffuse[i].n + 1;
        if (settings.specular) plan.specular_entries += specular[i].n + 1;
    }
    const std::size_t kept_count = strands - plan.culled_strands;
    plan.mean_screen_length_px = kept_count ? length_sum / double(kept_count) : 0.0;

    plan.entry_owner.resize(std::size_t(plan.diffuse_entries) + plan.specular_entries);
    if (!tile_order.empty() && tile_order.size() != strands)
        throw std::logic_error("plan_cache: the tile order has " + std::to_string(tile_order.size()) +
                               " strands, the hair " + std::to_string(strands));
    // Each kept strand's tiles, laid out in tile order (a running sum), then filled on every thread.
    const bool ordered = !tile_order.empty();
    uint32_t next_d = 0, next_s = plan.diffuse_entries;
    for (std::size_t k = 0; k < strands; ++k) {
        const std::size_t i = ordered ? tile_order[k] : k;
        gpu::StrandCacheTexel& t = plan.strands[i];
        t = {gpu::kNoTile, gpu::kNoTile, 0u, 0u};
        if (!extent[i].on_screen) continue;
        t.diffuse_tile = next_d;
        next_d += diffuse[i].n + 1;
        if (settings.specular) {
            t.specular_tile = next_s;
            next_s += specular[i].n + 1;
        }
    }
    parallel_for(strands, [&](std::size_t i) {
        gpu::StrandCacheTexel& t = plan.strands[i];
        if (!extent[i].on_screen) return;
        std::fill_n(plan.entry_owner.begin() + t.diffuse_tile, diffuse[i].n + 1, uint32_t(i));
        uint32_t n_s = 0;
        float f_s = 0.0f;
        if (settings.specular) {
            std::fill_n(plan.entry_owner.begin() + t.specular_tile, specular[i].n + 1, uint32_t(i));
            n_s = specular[i].n;
            f_s = specular[i].f;
        }
        t.levels = diffuse[i].n | (n_s << 16);
        // packUnorm2x16: round(clamp(f, 0, 1) * 65535), low half first (GLSL's definition).
        auto unorm16 = [](float f) {
            return static_cast<uint32_t>(std::lround(std::clamp(f, 0.0f, 1.0f) * 65535.0f));
        };
        t.fractions = unorm16(diffuse[i].f) | (unorm16(f_s) << 16);
    }, 0, 1024);
    return plan;
}

} // namespace fg::render
