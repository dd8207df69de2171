#version 460
// Hair BVH queries for tests/bvh/gpu_traversal_test.cpp: closest and any hit per ray, with the
// ray's strand optionally ignored.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "bvh_test_layout.h"
#include "lib/bvh_hair.glsl"

layout(local_size_x = kBvhTestGroupSize) in;
layout(scalar, set = 0, binding = kBvhTestBindingRays) readonly buffer Rays { BvhTestRay rays[]; };
layout(scalar, set = 0, binding = kBvhTestBindingResults) writeonly buffer Results { BvhTestHairResult results[]; };
layout(push_constant, scalar) uniform Push { BvhTestPush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    BvhTestRay r = rays[i];
    vec3 origin = (r.flags & kBvhTestOffsetOrigin) != 0u ? offset_ray_origin(r.origin, r.normal) : r.origin;
    results[i].closest = hair_closest_hit(origin, r.dir, r.tmax, r.ignore_strand);
    results[i].any = hair_any_hit(origin, r.dir, r.tmax, r.ignore_strand) ? 1u : 0u;
    results[i].origin = origin;
}
