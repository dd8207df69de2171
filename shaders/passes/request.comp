#version 460
// Pass 3: cache requests. Each hair sample marks the cache entries its resolve will read: the
// two points bracketing it at level N and the two at level N/2, for the diffuse and the
// specular cache. Only these entries are ever gathered (populated on demand).
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "render_common.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(set = 0, binding = kBindingSamplesTexel) uniform usamplerBuffer sample_records;
layout(scalar, set = 0, binding = kBindingRequests) buffer Requests { uint requests[]; };
// The same flags as texels: a storage-buffer read is done one lane at a time on lavapipe, a
// texel fetch for all of them. A stale 0 only costs an atomic that was not needed.
layout(set = 0, binding = kBindingRequestsTexel) uniform usamplerBuffer request_flags;
layout(push_constant, scalar) uniform Push { PassPush push; };

void mark(uint tile, float s, uint n, float f) {
    CacheTaps taps = cache_taps(s, n, f);
    for (int j = 0; j < 4; ++j)
        // Most entries are wanted by many samples: a read skips the atomic once one has set it.
        if (taps.w[j] > 0.0 && texelFetch(request_flags, int(tile + taps.k[j])).x == 0u)
            atomicOr(requests[tile + taps.k[j]], 1u);
}

void main() {
    uint index = pass_item(push.pass_arg0);
    if (index >= push.item_count) return;
    uvec2 record = texelFetch(sample_records, int(index)).xy;
    uint primitive = record_primitive(record);
    if (!primitive_is_hair(primitive)) return;
    uvec2 pixel;
    uint k;
    sample_of(index, pixel, k);
    vec4 hit;
    if (!hair_sample_hit(primitive, sample_position(pixel, k), hit)) return;
    float s = hair_s(primitive, hit.x);
    StrandCache c = strand_cache_of(texelFetch(point_strand, int(primitive)).x);
    if (c.diffuse_tile == kNoTile) return; // cannot happen for a visible strand; stay safe
    mark(c.diffuse_tile, s, c.n_d, c.f_d);
    if (HAS_SPECULAR && c.specular_tile != kNoTile) mark(c.specular_tile, s, c.n_s, c.f_s);
}
