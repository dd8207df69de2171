// Declarations and helpers every render pass shares: the frame uniforms, the hair texel
// buffers, the camera, the per-pixel sample pattern and the visibility record
// (visibility_record.glsl). Include after #version and the extensions
// (GL_EXT_scalar_block_layout, GL_GOOGLE_include_directive,
// GL_EXT_shader_explicit_arithmetic_types_int64).
#ifndef FG_RENDER_COMMON_GLSL
#define FG_RENDER_COMMON_GLSL
#include "render_layout.h"
#include "dispatch.glsl"
#include "lib/divide.glsl"
#include "visibility_record.glsl"

layout(constant_id = kSpecHasSkin) const bool HAS_SKIN = false;
layout(constant_id = kSpecOcclusionMode) const uint OCCLUSION_MODE = kOcclusionVolumetric;
layout(constant_id = kSpecLobeModel) const uint LOBE_MODEL = kLobeConeShell;
layout(constant_id = kSpecDiffuseIS) const bool DIFFUSE_IS = true;
layout(constant_id = kSpecSpecularIS) const bool SPECULAR_IS = false;
layout(constant_id = kSpecHasSpecular) const bool HAS_SPECULAR = true;
layout(constant_id = kSpecSkinOcclusion) const bool SKIN_OCCLUSION = true;
layout(constant_id = kSpecReference) const bool REFERENCE = false;
layout(constant_id = kSpecDensityAuto) const bool DENSITY_AUTO = false;
layout(constant_id = kSpecRayCull) const bool RAY_CULL = false;
layout(constant_id = kSpecNearField) const bool NEAR_FIELD = false;
layout(constant_id = kSpecLayerGrid) const bool LAYER_GRID = false;

layout(scalar, set = 0, binding = kBindingFrame) uniform FrameBlock { FrameUniforms frame; };
layout(set = 0, binding = kBindingHairPoints) uniform samplerBuffer hair_points;
layout(set = 0, binding = kBindingHairFrames) uniform samplerBuffer hair_frames;
layout(set = 0, binding = kBindingHairTangents) uniform samplerBuffer hair_tangents;
layout(set = 0, binding = kBindingPointStrand) uniform usamplerBuffer point_strand;
layout(set = 0, binding = kBindingStrands) uniform usamplerBuffer strands;
layout(set = 0, binding = kBindingStrandNormals) uniform samplerBuffer strand_normals;
layout(set = 0, binding = kBindingStrandCache) uniform usamplerBuffer strand_cache;

const float kPi = 3.14159265358979323846;

// One atomic per subgroup instead of one per lane: lanes of a subgroup would otherwise fight
// over the counter's cache line (needs GL_KHR_shader_subgroup_arithmetic, GL_EXT_shader_atomic_int64).
#define FG_COUNT(counter, value)                                                               \
    {                                                                                          \
        uint fg_total_ = subgroupAdd(uint(value)); /* a subgroup's share fits 32 bits */    \
        if (subgroupElect() && fg_total_ != 0u) atomicAdd(counter, uint64_t(fg_total_));     \
    }

// False once lavapipe's loop limiter (render_layout.h, kGatherRaysPerDispatch) is spent in this
// invocation: this loop must run twice, and with no budget left it runs once. The count is a
// float and the bound could be 2^31 + 2 for all the compiler knows (spp is at most 256), so
// neither the loop nor its outcome can be folded away, as an integer count's exit value is.
// A pass calls it after its last loop.
bool fg_loop_budget_left() {
    float runs = 0.0;
    for (uint n = 0u; n < 2u + (frame.spp & 0x80000000u); ++n) runs += 1.0;
    return runs == 2.0;
}

// Skin shading (skin_shading.glsl): rays per skin sample, and the radiance from their sum
// (a cosine-weighted estimate of E / pi, times the albedo).
uint skin_rays_per_sample() { return max(1u, frame.skin_rays / frame.spp); }
vec3 skin_radiance(vec3 sum) { return frame.skin_albedo * sum / float(skin_rays_per_sample()); }

// A lobe's value from the gathers' running sums (sum q L V T, sum q): 0 where no ray had weight.
vec3 gathered_value(vec4 acc) { return acc.a > 0.0 ? acc.rgb / acc.a : vec3(0.0); }

// ---- camera -------------------------------------------------------------------------------

vec3 camera_ray(vec2 pixel) {
    vec2 ndc = vec2(2.0 * pixel.x / float(frame.resolution.x) - 1.0,
                    1.0 - 2.0 * pixel.y / float(frame.resolution.y));
    return normalize(frame.forward + ndc.x * frame.tan_half_fov * frame.aspect * frame.right +
                     ndc.y * frame.tan_half_fov * frame.up);
}

// xy: pixel coordinates, z: view depth. Only for points in front of the near plane.
vec3 project(vec3 p) {
    vec3 v = p - frame.eye;
    float z = dot(v, frame.forward);
    float x = dot(v, frame.right) / (z * frame.tan_half_fov * frame.aspect);
    float y = dot(v, frame.up) / (z * frame.tan_half_fov);
    return vec3((x + 1.0) * 0.5 * float(frame.resolution.x), (1.0 - y) * 0.5 * float(frame.resolution.y), z);
}

float pixels_per_unit(float depth) {
    return 0.5 * float(frame.resolution.y) / (frame.tan_half_fov * depth);
}

// ---- sample pattern -----------------------------------------------------------------------

uint hash_u32(uint x) { // lowbias32 (Wellons): a full-avalanche 32-bit integer hash
    x ^= x >> 16; x *= 0x7feb352du;
    x ^= x >> 15; x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}
float u32_to_unit(uint u) { return float(u >> 8) * (1.0 / 16777216.0); }

// Sample k of a pixel: stratified on a sqrt(spp) x sqrt(spp) grid, jittered by a hash of the
// pixel and k only, so the pattern is the same in every frame and on every device.
uint sample_grid_side() { return uint(sqrt(float(frame.spp)) + 0.5); }
// The same for a caller that steps through k in order and keeps its cell, (k % side, k / side),
// itself: integer division is scalar on lavapipe (8 divisions per SIMD step), and a loop over
// the samples pays it in its innermost body.
vec2 sample_position_in_cell(uvec2 pixel, uint k, uvec2 cell, uint side) {
    uint h = hash_u32(pixel.x * 0x9e3779b9u ^ hash_u32(pixel.y ^ (k << 20)));
    vec2 jitter = vec2(u32_to_unit(h), u32_to_unit(hash_u32(h)));
    return vec2(pixel) + (vec2(cell) + jitter) / float(side);
}
vec2 sample_position(uvec2 pixel, uint k) {
    uint side = sample_grid_side();
    return sample_position_in_cell(pixel, k, uvec2(k % side, k / side), side);
}

uint sample_index(uvec2 pixel, uint k) {
    return (pixel.y * frame.resolution.x + pixel.x) * frame.spp + k;
}

// divmod_small's range holds every sample index (and so every pixel index) of the frame.
bool frame_fits_divmod_small() { return frame.resolution.x * frame.resolution.y < 1048576u; }

// The pixel of row-major pixel index `pixel_index`.
uvec2 pixel_of(uint pixel_index) {
    if (frame_fits_divmod_small())
        return divmod_small(pixel_index, frame.resolution.x, 1.0 / float(frame.resolution.x)).yx;
    return uvec2(pixel_index % frame.resolution.x, pixel_index / frame.resolution.x);
}

// The inverse of sample_index: the pixel and the sample number k of camera sample `index`.
void sample_of(uint index, out uvec2 pixel, out uint k) {
    if (frame_fits_divmod_small()) {
        uvec2 qk = divmod_small(index, frame.spp, 1.0 / float(frame.spp));
        k = qk.y;
        pixel = pixel_of(qk.x);
        return;
    }
    k = index % frame.spp;
    pixel = pixel_of(index / frame.spp);
}

// ---- hair ---------------------------------------------------------------------------------

// Hair segment (point i, i + 1) clipped to the near plane: world endpoints with radius in w and
// the parameter range [t0, t1] of the original segment they span. False when wholly behind.
bool clipped_segment(uint i, out vec4 a, out vec4 b, out float t0, out float t1) {
    a = texelFetch(hair_points, int(i));
    b = texelFetch(hair_points, int(i + 1));
    float za = dot(a.xyz - frame.eye, frame.forward);
    float zb = dot(b.xyz - frame.eye, frame.forward);
    float near = frame.near_depth;
    t0 = 0.0;
    t1 = 1.0;
    if (za <= near && zb <= near) return false;
    if (za <= near) t0 = (near - za) / (zb - za);
    if (zb <= near) t1 = (near - za) / (zb - za);
    vec4 a0 = a;
    a = mix(a0, b, t0);
    b = mix(a0, b, t1);
    return true;
}

// A hair segment in screen space: projected ends (pixels, view depth), world radii, and the
// parameter range of the original segment after near clipping.
struct ScreenSegment {
    vec3 pa, pb;
    float ra, rb;
    float t0, t1;
};

bool screen_segment(uint i, out ScreenSegment seg) {
    vec4 a, b;
    if (!clipped_segment(i, a, b, seg.t0, seg.t1)) return false;
    seg.pa = project(a.xyz);
    seg.pb = project(b.xyz);
    seg.pa.z = max(seg.pa.z, frame.near_depth);
    seg.pb.z = max(seg.pb.z, frame.near_depth);
    seg.ra = a.w;
    seg.rb = b.w;
    return true;
}

// Where a sample meets a screen segment: the closest point of the 2D projection, made
// perspective-correct. Returns (t along the original segment, squared pixel distance to the
// centreline, projected radius in pixels there, view depth of the round strand's surface). The
// surface depth sits in front of the axis by sqrt(r^2 - d^2): a sample past a segment's end
// (in its round cap) lies deeper than on the next segment's body, so at a joint the segment that
// really holds the sample wins the depth test. The raster and the resolve call this same
// function, so they agree on every hit bit for bit.
vec4 segment_sample(ScreenSegment seg, vec2 sample_px) {
    vec2 d = seg.pb.xy - seg.pa.xy;
    float len2 = dot(d, d);
    float ts = len2 > 0.0 ? clamp(dot(sample_px - seg.pa.xy, d) / len2, 0.0, 1.0) : 0.0;
    vec2 c = seg.pa.xy + ts * d;
    float inv_z = mix(1.0 / seg.pa.z, 1.0 / seg.pb.z, ts); // 1/z is linear in screen space
    float tw = clamp((ts / seg.pb.z) / inv_z, 0.0, 1.0);
    float depth = 1.0 / inv_z;
    float ppu = pixels_per_unit(depth);
    float radius_px = mix(seg.ra, seg.rb, tw) * ppu;
    vec2 off = sample_px - c;
    float d2 = dot(off, off);
    float surface = depth - sqrt(max(radius_px * radius_px - d2, 0.0)) / ppu;
    return vec4(mix(seg.t0, seg.t1, tw), d2, radius_px, max(surface, frame.near_depth));
}

// Where the hair sample at sample_px, whose record holds segment i (its first point), meets
// that segment: segment_sample's (t, d^2, radius, depth), the same value the raster kept.
// False (and zero) when the segment lies wholly behind the near plane.
bool hair_sample_hit(uint i, vec2 sample_px, out vec4 hit) {
    ScreenSegment seg;
    bool visible = screen_segment(i, seg);
    hit = visible ? segment_sample(seg, sample_px) : vec4(0.0);
    return visible;
}

// Normalized arc length of a point on segment (i, i + 1) at parameter t.
float hair_s(uint i, float t) {
    return mix(texelFetch(hair_frames, int(i)).w, texelFetch(hair_frames, int(i + 1)).w, t);
}

struct StrandCache {
    uint diffuse_tile, specular_tile;
    uint n_d, n_s;
    float f_d, f_s;
};

StrandCache strand_cache_of(uint strand) {
    uvec4 t = texelFetch(strand_cache, int(strand));
    StrandCache c;
    c.diffuse_tile = t.x;
    c.specular_tile = t.y;
    c.n_d = t.z & 0xffffu;
    c.n_s = t.z >> 16;
    vec2 f = unpackUnorm2x16(t.w);
    c.f_d = f.x;
    c.f_s = f.y;
    return c;
}

// The two entries (level N indices) that bracket s at level N and at level N/2, and the
// weights: value = (1 - f) * lerp at N/2 + f * lerp at N (docs/model.md 1.6).
struct CacheTaps {
    uint k[4];  // level N (k0, k0 + 1), level N/2 as level-N indices (2 j0, 2 j0 + 2)
    float w[4];
};

CacheTaps cache_taps(float s, uint n, float f) {
    CacheTaps taps;
    float x = clamp(s, 0.0, 1.0) * float(n);
    uint k0 = min(uint(x), n - 1u);
    float a = x - float(k0);
    float xh = clamp(s, 0.0, 1.0) * float(n / 2u);
    uint j0 = min(uint(xh), n / 2u - 1u);
    float b = xh - float(j0);
    taps.k[0] = k0;          taps.w[0] = f * (1.0 - a);
    taps.k[1] = k0 + 1u;     taps.w[1] = f * a;
    taps.k[2] = 2u * j0;     taps.w[2] = (1.0 - f) * (1.0 - b);
    taps.k[3] = 2u * j0 + 2u; taps.w[3] = (1.0 - f) * b;
    return taps;
}

#endif
