#version 460
// Pass 5: gather. One invocation per requested cache entry: its shading point at s = k / N on
// the strand, then the diffuse or the specular cone-shell gather (hair_gather.glsl). Lanes of a
// subgroup hold neighbouring entries of one strand, so ray i of every lane leaves nearly the
// same place in nearly the same direction: coherent traversal on 8-wide lavapipe and on GPUs.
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
layout(set = 0, binding = kBindingEntryOwner) uniform usamplerBuffer entry_owner;
layout(scalar, set = 0, binding = kBindingGatherList) readonly buffer GatherList {
    GatherListHeader header;
    uint entries[];
};
// Running sums (sum q L V T, sum q) per entry: the first of a gather's dispatches starts them.
layout(scalar, set = 0, binding = kBindingCacheValues) buffer CacheValues { vec4 cache_values[]; };
layout(scalar, set = 0, binding = kBindingCounters) buffer Counters { RenderCounters counters; };
layout(push_constant, scalar) uniform Push { PassPush push; };

void main() {
    // This chunk of the list: [first_item, first_item + item_count).
    uint item = pass_item(1u);
    if (item >= push.item_count) return;
    uint slot = push.first_item + item;
    if (slot >= header.count) return;
    uint e = entries[slot];
    uint strand = texelFetch(entry_owner, int(e)).x;
    StrandCache c = strand_cache_of(strand);
    bool specular = e >= frame.diffuse_entries;
    uint tile = specular ? c.specular_tile : c.diffuse_tile;
    uint n = specular ? c.n_s : c.n_d;
    HairPoint hp = hair_point_at_s(strand, float(e - tile) / float(n));
    GatherCounts counts = gather_counts_none();
    uint first_ray = push.pass_arg0, ray_count = push.pass_arg1;
    vec4 acc = first_ray == 0u ? vec4(0.0) : cache_values[e];
    gather_point(hp, specular, normalize(frame.eye - hp.p), first_ray, ray_count, acc, counts);
    cache_values[e] = acc;
    // Subgroup operations act on the active lanes: those that returned above take no part.
    FG_COUNT(counters.gather_rays, counts.traced);
    FG_COUNT(counters.skipped_rays, counts.skipped);
    FG_COUNT(counters.culled_rays, counts.culled);
    FG_COUNT(counters.proved_rays, counts.proved);
    FG_COUNT(counters.specular_gathered, specular && first_ray == 0u ? 1u : 0u);
    FG_COUNT(counters.diffuse_gathered, !specular && first_ray == 0u ? 1u : 0u);
    FG_COUNT(counters.truncated_invocations, fg_loop_budget_left() ? 0u : 1u);
}
