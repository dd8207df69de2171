#version 460
// Reference mode (no cache), instead of passes 3-5: one invocation per hair sample and lobe
// gathers at the sample's own point on the strand with the reference ray count. Kept out of the
// resolve's per-pixel sample loop on purpose: lavapipe (Mesa 22.3) loses invocations when BVH
// traversal runs inside that loop, and this layout mirrors the gather pass, which does not.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_vote : require
#include "render_common.glsl"
#include "hair_point.glsl"
#include "hair_gather.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(set = 0, binding = kBindingSamplesTexel) uniform usamplerBuffer sample_records;
// Running sums (sum q L V T, sum q) per sample and lobe, as in gather.comp.
layout(scalar, set = 0, binding = kBindingReferenceValues) buffer Values { vec4 reference_values[]; };
layout(scalar, set = 0, binding = kBindingCounters) buffer Counters { RenderCounters counters; };
layout(push_constant, scalar) uniform Push { PassPush push; };

void main() {
    // Items [first_item, first_item + item_count) of 2 * samples: (sample, lobe) pairs.
    uint item = pass_item(1u);
    if (item >= push.item_count) return;
    uint pair = push.first_item + item;
    uint index = pair / 2u;
    bool specular = (pair & 1u) != 0u;
    uvec2 record = texelFetch(sample_records, int(index)).xy;
    uint primitive = record_primitive(record);
    if (!primitive_is_hair(primitive)) return;
    uvec2 pixel;
    uint k;
    sample_of(index, pixel, k);
    vec4 hit;
    if (!hair_sample_hit(primitive, sample_position(pixel, k), hit)) return;
    HairPoint hp = hair_point_at(texelFetch(point_strand, int(primitive)).x, primitive, hit.x);
    GatherCounts counts = gather_counts_none();
    uint first_ray = push.pass_arg0, ray_count = push.pass_arg1;
    vec4 acc = first_ray == 0u ? vec4(0.0) : reference_values[pair];
    if (!specular || HAS_SPECULAR)
        gather_point(hp, specular, normalize(frame.eye - hp.p), first_ray, ray_count, acc, counts);
    reference_values[pair] = acc;
    FG_COUNT(counters.gather_rays, counts.traced);
    FG_COUNT(counters.skipped_rays, counts.skipped);
    FG_COUNT(counters.culled_rays, counts.culled);
    FG_COUNT(counters.proved_rays, counts.proved);
    FG_COUNT(counters.truncated_invocations, fg_loop_budget_left() ? 0u : 1u);
}
