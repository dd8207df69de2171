#pragma once
// The per-strand shading cache's shape for one frame (docs/model.md 1.6): from each strand's
// screen-space length, its power-of-two levels N (diffuse and specular separately), the blend
// fraction f between levels N/2 and N, and its tiles of N + 1 entries in one pool. Strands that
// fall outside the frame get no tile, so no cache point of theirs can ever be gathered.
#include "render/camera.h"
#include "render_layout.h"
#include "scene/scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace fg::render {

struct CacheLevel {
    uint32_t n = 0;  // N, a power of two >= 2: entries k = 0..N at s = k / N
    float f = 0.0f;  // blend: lerp(C_{N/2}, C_N, f)
};

// n = screen_length / density clamped to [n_min, n_max]; l = log2 n; N = 2^(floor(l) + 1);
// f = l - floor(l). Requires 1 <= n_min <= n_max and density > 0.
CacheLevel cache_level(float screen_length_px, float density_px, float n_min, float n_max);

struct CacheSettings {
    // The scene format's defaults (scene/scene.h), as set_render_settings converts them.
    float diffuse_density_px = scene::RenderSettings{}.diffuse_density; // pixels per diffuse point
    float specular_density_px = scene::RenderSettings{}.specular_density;
    float min_points = float(scene::RenderSettings{}.min_points); // clamp of n (not N)
    float max_points = float(scene::RenderSettings{}.max_points);
    bool specular = true;             // no specular tiles at all when false
    bool operator==(const CacheSettings&) const = default;
};

struct StrandGeometryView {
    std::span<const glm::vec4> points;          // xyz position, w radius
    std::span<const uint32_t> strand_offsets;   // strand i: points[o[i] .. o[i+1])
};

struct CachePlan {
    std::vector<gpu::StrandCacheTexel> strands; // one per strand
    std::vector<uint32_t> entry_owner;          // strand of each entry (diffuse, then specular)
    uint32_t diffuse_entries = 0;
    uint32_t specular_entries = 0;
    uint32_t culled_strands = 0;
    double mean_screen_length_px = 0.0;         // over the strands kept
};

// Tiles are laid out in `tile_order` (a permutation of the strands, render/strand_order.h), or
// in strand order when it is empty. Projected on every hardware thread; the same plan on any
// number of them.
CachePlan plan_cache(const StrandGeometryView& hair, const Camera& camera, float near_depth,
                     const CacheSettings& settings, std::span<const uint32_t> tile_order = {});

// Screen-space length of a strand in pixels (segments clipped to the near plane) and whether
// any of it (grown by its radius) lands inside the frame.
struct StrandScreenExtent {
    float length_px = 0.0f;
    bool on_screen = false;
};
StrandScreenExtent strand_screen_extent(std::span<const glm::vec4> points, const Camera& camera,
                                        float near_depth);

} // namespace fg::render
