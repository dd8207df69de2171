#version 460
// Pass 2: hair visibility. Each invocation rasterizes one hair segment: it walks the pixels its
// projected capsule can touch along the major axis, tests every sample exactly, and keeps the
// nearest hit per sample with a 64-bit atomicMin of (depth, point index). Order-independent,
// so the result is the same on any thread count.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#include "render_common.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(scalar, set = 0, binding = kBindingSamples) buffer Samples { uint64_t samples[]; };
layout(push_constant, scalar) uniform Push { PassPush push; };

// Upper bound on the pixels one segment may visit: a strand right at the lens cannot stall the
// frame (it is drawn incompletely instead).
const uint kMaxPixelsPerSegment = 1u << 18;

void main() {
    uint group = interleaved_group(gl_WorkGroupID.x, gl_NumWorkGroups.x, push.pass_arg0);
    uint i = group * kRenderGroupSize + gl_LocalInvocationID.x;
    if (i + 1u >= frame.point_count) return;
    if (texelFetch(point_strand, int(i)).x != texelFetch(point_strand, int(i + 1u)).x) return;
    ScreenSegment seg;
    if (!screen_segment(i, seg)) return;

    float r_max = max(seg.ra * pixels_per_unit(seg.pa.z), seg.rb * pixels_per_unit(seg.pb.z));
    vec2 d = seg.pb.xy - seg.pa.xy;
    bool x_major = abs(d.x) >= abs(d.y);
    vec2 a = x_major ? seg.pa.xy : seg.pa.yx; // (major, minor)
    vec2 dd = x_major ? d : d.yx;
    ivec2 res = x_major ? ivec2(frame.resolution) : ivec2(frame.resolution.yx);
    float slope = dd.x != 0.0 ? dd.y / dd.x : 0.0;
    // Half-width of the capsule along the minor axis at a column centre, plus the minor-axis
    // drift across half a column: every pixel the capsule overlaps in the column is inside.
    float half_minor = r_max * sqrt(1.0 + slope * slope) + 0.5 * abs(slope);
    int m0 = max(int(floor(min(a.x, a.x + dd.x) - r_max)), 0);
    int m1 = min(int(floor(max(a.x, a.x + dd.x) + r_max)), res.x - 1);
    uint visited = 0u;
    for (int m = m0; m <= m1 && visited < kMaxPixelsPerSegment; ++m) {
        float t = dd.x != 0.0 ? clamp((float(m) + 0.5 - a.x) / dd.x, 0.0, 1.0) : 0.0;
        float c = a.y + t * dd.y;
        int n0 = max(int(floor(c - half_minor)), 0);
        int n1 = min(int(floor(c + half_minor)), res.y - 1);
        for (int n = n0; n <= n1; ++n) {
            ++visited;
            uvec2 pixel = x_major ? uvec2(m, n) : uvec2(n, m);
            for (uint k = 0u; k < frame.spp; ++k) {
                vec4 hit = segment_sample(seg, sample_position(pixel, k));
                if (hit.y > hit.z * hit.z) continue;
                atomicMin(samples[sample_index(pixel, k)], make_record(hit.w, i));
            }
        }
    }
}
