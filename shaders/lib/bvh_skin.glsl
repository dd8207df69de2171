// Ray queries against the skin BVH (layout: shaders/shared/bvh_layout.h).
//
//   SkinHit skin_closest_hit(vec3 origin, vec3 dir, float tmax)
//         nearest triangle at t in (0, tmax) (t in units of |dir|; dir need not be unit):
//         t, mesh triangle index, barycentrics of its 2nd and 3rd vertex; a miss has
//         triangle == kBvhNoHit and t == tmax. For camera rays.
//   SkinHit skin_closest_hit_point(vec3 origin, vec3 dir, float tmax, out vec3 point)
//         the same, and the hit point as the barycentric blend of the triangle's vertices: its
//         error is a few ulps of the vertices (what offset_ray_origin covers), where
//         origin + t dir errs by ulps of the ray's length. For rays leaving the hit point.
//   bool skin_any_hit(vec3 origin, vec3 dir, float tmax)
//         whether any triangle lies at t in (0, tmax), stopping at the first found. For
//         occlusion (gather) rays.
// Rays that start on the skin must start at offset_ray_origin(p, n) (lib/ray.glsl), n the
// geometric normal on the side they leave to: then they never hit their own triangle.
//
// A pass that includes this file binds (set 0):
//   kBindingSkinNodes      uniform texel buffer RGBA32UI (host: GpuBvh::nodes)
//   kBindingSkinTriangles  uniform texel buffer RGBA32F (host: GpuBvh::prims)
//
// Traversal: lib/bvh_traverse_loop.glsl (one loop for both BVHs) with the leaf test below.
#ifndef FG_BVH_SKIN_GLSL
#define FG_BVH_SKIN_GLSL

#include "bindings.h"
#include "bvh_layout.h"
#include "lib/ray.glsl"
#include "lib/bvh_traverse.glsl"
#include "lib/ray_triangle.glsl"

layout(set = 0, binding = kBindingSkinNodes) uniform usamplerBuffer fg_skin_nodes;
layout(set = 0, binding = kBindingSkinTriangles) uniform samplerBuffer fg_skin_triangles;

// Intersects leaf [first, first + count); true when `any` and something was hit.
bool fg_skin_leaf(WatertightRay wr, uint first, uint count, bool any, inout SkinHit hit,
                  inout vec3 point) {
    for (uint i = first; i < first + count; ++i) {
        int base = int(i * kSkinTriangleTexels);
        vec4 a = texelFetch(fg_skin_triangles, base);
        vec4 b = texelFetch(fg_skin_triangles, base + 1);
        vec4 c = texelFetch(fg_skin_triangles, base + 2);
        float t;
        vec2 bary;
        if (intersect_triangle(wr, hit.t, a.xyz, b.xyz, c.xyz, t, bary)) {
            hit.t = t;
            hit.triangle = floatBitsToUint(a.w);
            hit.barycentric = bary;
            if (any) return true;
            point = (1.0 - bary.x - bary.y) * a.xyz + bary.x * b.xyz + bary.y * c.xyz;
        }
    }
    return false;
}

SkinHit fg_skin_trace(vec3 origin, vec3 dir, float tmax, bool any, out vec3 point) {
    point = vec3(0.0);
    SkinHit hit = SkinHit(tmax, kBvhNoHit, vec2(0.0));
    WatertightRay wr = watertight_setup(origin, dir);
    vec3 inv = safe_inverse(dir);
#define FG_BVH_NODES fg_skin_nodes
#define FG_BVH_LEAF(first, count) fg_skin_leaf(wr, first, count, any, hit, point)
#include "lib/bvh_traverse_loop.glsl"
    return hit;
}

SkinHit skin_closest_hit_point(vec3 origin, vec3 dir, float tmax, out vec3 point) {
    return fg_skin_trace(origin, dir, tmax, false, point);
}

SkinHit skin_closest_hit(vec3 origin, vec3 dir, float tmax) {
    vec3 point;
    return fg_skin_trace(origin, dir, tmax, false, point);
}

bool skin_any_hit(vec3 origin, vec3 dir, float tmax) {
    vec3 point;
    return fg_skin_trace(origin, dir, tmax, true, point).triangle != kBvhNoHit;
}

#endif
