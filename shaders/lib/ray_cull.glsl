// Exact culling of gather rays against the skin (layout and proof: shaders/shared/
// ray_cull_layout.h; host: host/render/ray_cull.cpp, host/bvh/direction_mask.cpp).
//
//   RayCullMask ray_cull_mask(uint strand, float s)
//         the mask of direction bins of the strand's range holding s, fetched once per shading
//         point (two texels);
//         a point nearer the root than kRayCullMinS gets a full mask (nothing culled).
//   bool ray_cull_may_hit(RayCullMask m, vec3 w)
//         false only when a ray from the point along w provably misses every skin triangle:
//         a few ALU ops, against a traversal of the skin BVH.
//
// A pass that includes this file binds (set 0):
//   kBindingRayCull  uniform texel buffer RGBA32UI (host: skin_cull_masks)
#ifndef FG_RAY_CULL_GLSL
#define FG_RAY_CULL_GLSL

#include "bindings.h"
#include "ray_cull_layout.h"

layout(set = 0, binding = kBindingRayCull) uniform usamplerBuffer fg_ray_cull;

struct RayCullMask {
    uvec4 lo; // bins 0-127
    uvec4 hi; // bins 128-255
};

RayCullMask ray_cull_mask(uint strand, float s) {
    if (!(s >= kRayCullMinS)) return RayCullMask(uvec4(0xffffffffu), uvec4(0xffffffffu));
    uint range = min(uint(s * float(kRayCullRanges)), kRayCullRanges - 1u);
    int base = int(strand * kRayCullTexels + 2u * range);
    return RayCullMask(texelFetch(fg_ray_cull, base), texelFetch(fg_ray_cull, base + 1));
}

// Octahedral bin (host twin: bvh::direction_bin). The folds take the sign of x >= 0 as +1,
// never GLSL's sign(0) = 0, which would send a lower-hemisphere direction with x = 0 to the
// map's edge, away from its own cell.
uint ray_cull_bin(vec3 w) {
    float l1 = abs(w.x) + abs(w.y) + abs(w.z);
    vec2 p = w.xy / l1;
    if (w.z < 0.0)
        p = (1.0 - abs(p.yx)) * mix(vec2(-1.0), vec2(1.0), greaterThanEqual(p, vec2(0.0)));
    const float half_side = 0.5 * float(kRayCullSide);
    uvec2 cell = min(uvec2(max((p + 1.0) * half_side, vec2(0.0))), uvec2(kRayCullSide - 1u));
    return cell.y * kRayCullSide + cell.x;
}

bool ray_cull_may_hit(RayCullMask m, vec3 w) {
    float l1 = abs(w.x) + abs(w.y) + abs(w.z);
    if (!(l1 > 0.0 && l1 < 1e30)) return true; // no bin for a degenerate direction
    uint bin = ray_cull_bin(w);
    uvec4 words = bin >= 128u ? m.hi : m.lo;
    uint word = words[(bin >> 5) & 3u];
    return ((word >> (bin & 31u)) & 1u) != 0u;
}

#endif
