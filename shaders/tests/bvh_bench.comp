#version 460
// Occlusion-ray throughput for tests/bench/bench_bvh.cpp: one any-hit query per ray, rays read
// as two RGBA32F texels (origin, tmax), (dir, strand to ignore) so the ray fetch costs what a gather pass's
// would; BENCH_HAIR selects the hair BVH instead of the skin's.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "bvh_test_layout.h"
#ifdef BENCH_HAIR
#include "lib/bvh_hair.glsl"
#else
#include "lib/bvh_skin.glsl"
#endif

layout(local_size_x = kBvhTestGroupSize) in;
layout(set = 0, binding = kBvhTestBindingRays) uniform samplerBuffer rays;
layout(scalar, set = 0, binding = kBvhTestBindingResults) writeonly buffer Results { uint occluded[]; };
layout(push_constant, scalar) uniform Push { BvhTestPush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    vec4 a = texelFetch(rays, int(2u * i));
    vec4 b = texelFetch(rays, int(2u * i + 1u));
#ifdef BENCH_HAIR
    bool hit = hair_any_hit(a.xyz, b.xyz, a.w, floatBitsToUint(b.w)); // w: the strand to ignore
#else
    bool hit = skin_any_hit(a.xyz, b.xyz, a.w);
#endif
    occluded[i] = hit ? 1u : 0u;
}
