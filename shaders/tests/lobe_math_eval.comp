#version 460
// The lobe library's scalar functions: device-independent trig and the raised-triangular warp.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "lobe_test_layout.h"
#include "lib/lobes.glsl"

layout(local_size_x = kLobeMathGroupSize) in;

layout(scalar, set = 0, binding = kLobeMathBindingInput) readonly buffer Input { vec2 inputs[]; };
layout(scalar, set = 0, binding = kLobeMathBindingOutput) writeonly buffer Output { LobeMathOut outputs[]; };
layout(push_constant, scalar) uniform Push { LobeMathPush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    vec2 ab = inputs[i];
    LobeMathOut o;
    lobe_sincos(ab.x, o.sin_a, o.cos_a);
    lobe_sincos_turns(ab.x, o.sin_turns, o.cos_turns);
    o.atan2_ba = lobe_atan2_upper(ab.y, ab.x);
    o.warp = raised_triangular_warp(ab.x);
    o.pdf = raised_triangular_pdf(ab.x);
    o.cdf = raised_triangular_cdf(ab.x);
    outputs[i] = o;
}
