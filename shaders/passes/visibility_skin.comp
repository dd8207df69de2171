#version 460
// Pass 1: skin visibility. One camera ray per sample against the skin BVH (closest hit); the
// record it writes (or the empty record) initializes the sample for the hair raster after it.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "render_common.glsl"
#include "lib/bvh_skin.glsl"
#include "lib/skin_balls.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(scalar, set = 0, binding = kBindingSamples) writeonly buffer Samples { uint64_t samples[]; };
layout(push_constant, scalar) uniform Push { PassPush push; };

void main() {
    uint index = pass_item(push.pass_arg0);
    if (index >= push.item_count) return;
    uvec2 pixel;
    uint k;
    sample_of(index, pixel, k);
    vec3 dir = camera_ray(sample_position(pixel, k));
    // A camera ray that misses the skin's bounding ball misses the skin: no traversal. The
    // ball's radius covers the test's rounding (16 ulps of the origin's distance) for origins in
    // the scene's bounds; the eye may lie farther out, so 16 ulps of its own distance more.
    vec3 d = frame.eye - frame.skin_bound.xyz;
    float r = frame.skin_bound.w + 16.0 * 1.1920929e-7 * length(d);
    SkinHit hit = SkinHit(kRayInfinity, kBvhNoHit, vec2(0.0));
    if (ray_may_reach_ball(d, r * r, dir)) hit = skin_closest_hit(frame.eye, dir, kRayInfinity);
    float depth = hit.t * dot(dir, frame.forward);
    samples[index] = hit.triangle == kBvhNoHit || !(depth > frame.near_depth)
        ? kEmptyRecord : make_record(depth, hit.triangle | kPrimitiveSkinBit);
}
