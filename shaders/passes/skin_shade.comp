#version 460
// Pass 5b: skin shading. One invocation per skin sample (skin_list.comp); it gathers its own rays
// (skin_shading.glsl) and leaves its radiance for the resolve. Kept out of the resolve's
// per-pixel sample loop on purpose, like reference_gather.comp: lavapipe (Mesa 22.3) lost
// invocations when BVH traversal ran inside that loop.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_vote : require
#include "render_common.glsl"
#include "hair_point.glsl"
#include "hair_gather.glsl"
#include "skin_shading.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(set = 0, binding = kBindingSamplesTexel) uniform usamplerBuffer sample_records;
// Per sample the running sum of its skin rays' radiance (shade_skin), over this pass's dispatches.
layout(scalar, set = 0, binding = kBindingSkinValues) buffer SkinValues { vec4 skin_values[]; };
layout(scalar, set = 0, binding = kBindingCounters) buffer Counters { RenderCounters counters; };
layout(scalar, set = 0, binding = kBindingSkinList) readonly buffer SkinList {
    GatherListHeader skin_header;
    uint skin_samples[];
};
layout(push_constant, scalar) uniform Push { PassPush push; };

void main() {
    // Listed samples [first_item, first_item + item_count), interleaved: some are costlier.
    uint item = pass_item(push.pass_arg0);
    if (item >= push.item_count) return;
    uint index = skin_samples[push.first_item + item];
    uvec2 record = texelFetch(sample_records, int(index)).xy;
    uint primitive = record_primitive(record); // a skin sample: the list holds no other
    GatherCounts counts = gather_counts_none();
    uint first_ray = push.pass_arg1;
    uvec2 pixel;
    uint k;
    sample_of(index, pixel, k);
    vec3 dir = camera_ray(sample_position(pixel, k));
    vec3 sum = first_ray == 0u ? vec3(0.0) : skin_values[index].rgb;
    shade_skin(primitive & ~kPrimitiveSkinBit, dir, record_depth(record), pixel, k, first_ray,
               sum, counts);
    skin_values[index] = vec4(sum, 1.0);
    FG_COUNT(counters.skin_samples, first_ray == 0u ? 1u : 0u);
    FG_COUNT(counters.skin_shading_rays, counts.traced);
    FG_COUNT(counters.proved_rays, counts.proved); // with the gathers': one count of proofs
    FG_COUNT(counters.truncated_invocations, fg_loop_budget_left() ? 0u : 1u);
}
