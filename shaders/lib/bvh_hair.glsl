// Ray queries against the hair BVH (layout: shaders/shared/bvh_layout.h). The primitive is the
// round cone of each segment (lib/ray_round_cone.glsl).
//
//   HairHit hair_closest_hit(vec3 origin, vec3 dir, float tmax, uint ignore_strand)
//         nearest segment at t in (0, tmax) (units of |dir|): t, segment id (index of its first
//         point in the groom), strand, s in [0, 1] along the segment; a miss has
//         segment == kBvhNoHit and t == tmax.
//   bool hair_any_hit(vec3 origin, vec3 dir, float tmax, uint ignore_strand)
//         whether any segment lies at t in (0, tmax), stopping at the first found.
// ignore_strand: the strand a ray leaves from, whose own segments are skipped (no epsilon
// needed for rays that start on their own strand's surface, and its other segments, at bends,
// never shadow it); kBvhNoHit to skip none. A segment whose round cone holds the origin is
// never hit (lib/ray_round_cone.glsl: only entries count), whichever strand it belongs to.
//
// A pass that includes this file binds (set 0):
//   kBindingHairNodes       uniform texel buffer RGBA32UI (host: GpuBvh::nodes)
//   kBindingHairSegments    uniform texel buffer RGBA32F  (host: GpuBvh::prims)
//   kBindingHairSegmentIds  uniform texel buffer RG32UI   (host: GpuBvh::ids)
//
// Traversal: lib/bvh_traverse_loop.glsl with the leaf test below; a segment's ids are fetched
// only once its cone is hit.
#ifndef FG_BVH_HAIR_GLSL
#define FG_BVH_HAIR_GLSL

#include "bindings.h"
#include "bvh_layout.h"
#include "lib/ray.glsl"
#include "lib/bvh_traverse.glsl"
#include "lib/ray_round_cone.glsl"

layout(set = 0, binding = kBindingHairNodes) uniform usamplerBuffer fg_hair_nodes;
layout(set = 0, binding = kBindingHairSegments) uniform samplerBuffer fg_hair_segments;
layout(set = 0, binding = kBindingHairSegmentIds) uniform usamplerBuffer fg_hair_segment_ids;

bool fg_hair_leaf(vec3 origin, vec3 dir, uint first, uint count, uint ignore_strand, bool any,
                  inout HairHit hit) {
    for (uint i = first; i < first + count; ++i) {
        int base = int(i * kHairSegmentTexels);
        vec4 a = texelFetch(fg_hair_segments, base);
        vec4 b = texelFetch(fg_hair_segments, base + 1);
        float t, s;
        if (intersect_round_cone(origin, dir, hit.t, a, b, t, s)) {
            uvec2 ids = texelFetch(fg_hair_segment_ids, int(i)).xy;
            if (ids.y == ignore_strand) continue;
            hit = HairHit(t, ids.x, ids.y, s);
            if (any) return true;
        }
    }
    return false;
}

HairHit fg_hair_trace(vec3 origin, vec3 dir, float tmax, uint ignore_strand, bool any) {
    HairHit hit = HairHit(tmax, kBvhNoHit, kBvhNoHit, 0.0);
    vec3 inv = safe_inverse(dir);
#define FG_BVH_NODES fg_hair_nodes
#define FG_BVH_LEAF(first, count) fg_hair_leaf(origin, dir, first, count, ignore_strand, any, hit)
#include "lib/bvh_traverse_loop.glsl"
    return hit;
}

HairHit hair_closest_hit(vec3 origin, vec3 dir, float tmax, uint ignore_strand) {
    return fg_hair_trace(origin, dir, tmax, ignore_strand, false);
}

bool hair_any_hit(vec3 origin, vec3 dir, float tmax, uint ignore_strand) {
    return fg_hair_trace(origin, dir, tmax, ignore_strand, true).segment != kBvhNoHit;
}

#endif
