#version 460
// Rotation-minimizing frames of frame.glsl along each strand (one invocation per strand),
// tangents from the nearest non-degenerate segments on either side of each point.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "lobe_test_layout.h"
#include "lib/frame.glsl"

layout(local_size_x = kFrameEvalGroupSize) in;

layout(scalar, set = 0, binding = kFrameEvalBindingStrands) readonly buffer Strands { FrameEvalStrand strands[]; };
layout(scalar, set = 0, binding = kFrameEvalBindingPoints) readonly buffer Points { vec3 points[]; };
layout(scalar, set = 0, binding = kFrameEvalBindingFrames) writeonly buffer Frames { FrameEvalOut frames[]; };
layout(push_constant, scalar) uniform Push { FrameEvalPush push; };

// Tangent at point i of the strand [first, first + count).
vec3 tangent_at(uint first, uint count, uint i, vec3 fallback) {
    vec3 d_in = vec3(0.0), d_out = vec3(0.0), d;
    bool has_in = false, has_out = false;
    for (uint j = i; j > 0u && !has_in; --j)
        has_in = frame_segment_direction(points[first + j - 1u], points[first + j], d_in);
    for (uint j = i; j + 1u < count && !has_out; ++j)
        has_out = frame_segment_direction(points[first + j], points[first + j + 1u], d_out);
    return frame_vertex_tangent(d_in, has_in, d_out, has_out, fallback);
}

void main() {
    uint si = gl_GlobalInvocationID.x;
    if (si >= push.strand_count) return;
    FrameEvalStrand st = strands[si];
    if (st.count == 0u) return;
    float l2 = dot(st.x0, st.x0);
    vec3 fallback = l2 > 0.0 ? frame_orthonormal_basis(st.x0 * inversesqrt(l2)) : vec3(0.0, 0.0, 1.0);
    HairFrame f = frame_root(tangent_at(st.first, st.count, 0u, fallback), st.x0);
    frames[st.first] = FrameEvalOut(f.t, f.x, f.y);
    for (uint i = 1u; i < st.count; ++i) {
        vec3 t1 = tangent_at(st.first, st.count, i, fallback);
        f = frame_transport(f, points[st.first + i - 1u], points[st.first + i], t1);
        frames[st.first + i] = FrameEvalOut(f.t, f.x, f.y);
    }
}
