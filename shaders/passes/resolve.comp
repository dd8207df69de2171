#version 460
// Pass 6: resolve. Per pixel, each sample becomes radiance: background from the environment,
// skin from skin_shade's gathers, hair from the shading cache (two levels blended, docs/model.md
// 1.6) or, in reference mode, from gathers at the sample itself. No ray is traced here. A box
// filter over the pixel's samples, summed in a fixed order: the image is the same bit for bit
// on any thread count.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "render_common.glsl"
#include "hair_point.glsl"
#include "render_environment.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(set = 0, binding = kBindingSamplesTexel) uniform usamplerBuffer sample_records;
layout(set = 0, binding = kBindingCacheTexel) uniform samplerBuffer cache_values;
layout(set = 0, binding = kBindingReferenceTexel) uniform samplerBuffer reference_values;
layout(set = 0, binding = kBindingSkinTexel) uniform samplerBuffer skin_values;
layout(scalar, set = 0, binding = kBindingPixels) writeonly buffer Pixels { PixelOut pixels[]; };
layout(scalar, set = 0, binding = kBindingCounters) buffer Counters { RenderCounters counters; };
layout(push_constant, scalar) uniform Push { PassPush push; };

// Value of a strand's cache at s: lerp(C_{N/2}(s), C_N(s), f), each linear along the strand.
vec3 cache_lookup(uint tile, float s, uint n, float f) {
    CacheTaps taps = cache_taps(s, n, f);
    vec3 v = vec3(0.0);
    for (int j = 0; j < 4; ++j)
        if (taps.w[j] > 0.0) v += taps.w[j] * gathered_value(texelFetch(cache_values, int(tile + taps.k[j])));
    return v;
}

void main() {
    uint index = pass_item(push.pass_arg0);
    if (index >= push.item_count) return;
    uvec2 pixel = pixel_of(index);

    vec3 beauty = vec3(0.0), diffuse = vec3(0.0), specular = vec3(0.0);
    float depth = uintBitsToFloat(0x7f800000u); // +inf: nothing hit
    uint covered = 0u, on_hair = 0u;
    uint side = sample_grid_side();
    uint centre = (side / 2u) * side + side / 2u;
    uint strand_id = 0xffffffffu, centre_points = 0u;

    uint resolved = 0u;
    uint cx = 0u, cy = 0u; // sample k's cell, (k % side, k / side), without a division
    for (uint k = 0u; k < frame.spp; ++k) {
        ++resolved;
        vec2 sp = sample_position_in_cell(pixel, k, uvec2(cx, cy), side);
        if (++cx == side) {
            cx = 0u;
            ++cy;
        }
        vec3 dir = camera_ray(sp);
        uvec2 record = texelFetch(sample_records, int(sample_index(pixel, k))).xy;
        uint primitive = record_primitive(record);
        if (primitive == kPrimitiveNone) {
            beauty += environment_radiance(dir);
            continue;
        }
        ++covered;
        float z = record_depth(record);
        depth = min(depth, z);
        if ((primitive & kPrimitiveSkinBit) != 0u) {
            vec3 c = HAS_SKIN ? skin_radiance(texelFetch(skin_values, int(sample_index(pixel, k))).rgb)
                              : vec3(0.0);
            beauty += c;
            diffuse += c;
            continue;
        }
        ++on_hair;
        vec4 hit;
        hair_sample_hit(primitive, sp, hit);
        uint strand = texelFetch(point_strand, int(primitive)).x;
        StrandCache c = strand_cache_of(strand);
        if (k == centre) {
            strand_id = strand;
            centre_points = c.diffuse_tile != kNoTile ? c.n_d + 1u : 0u;
        }
        vec3 ld, ls;
        if (REFERENCE) { // gathered per sample by reference_gather.comp
            uint pair = 2u * sample_index(pixel, k);
            ld = gathered_value(texelFetch(reference_values, int(pair)));
            ls = HAS_SPECULAR ? gathered_value(texelFetch(reference_values, int(pair + 1u))) : vec3(0.0);
        } else {
            float s = hair_s(primitive, hit.x);
            ld = c.diffuse_tile != kNoTile ? cache_lookup(c.diffuse_tile, s, c.n_d, c.f_d) : vec3(0.0);
            ls = (HAS_SPECULAR && c.specular_tile != kNoTile)
                     ? cache_lookup(c.specular_tile, s, c.n_s, c.f_s) : vec3(0.0);
        }
        vec3 d = frame.kd * ld, sp_c = frame.ks * ls;
        beauty += d + sp_c;
        diffuse += d;
        specular += sp_c;
    }

    float inv = 1.0 / float(frame.spp);
    PixelOut o;
    o.beauty = vec4(beauty * inv, float(covered) * inv);
    o.diffuse = diffuse * inv;
    o.specular = specular * inv;
    o.depth = depth;
    o.strand = strand_id;
    o.hair_coverage = float(on_hair) * inv;
    o.cache_points = centre_points;
    pixels[index] = o;

    FG_COUNT(counters.hair_samples, on_hair);
    FG_COUNT(counters.resolved_samples, resolved);
}
