#version 460
// volumetric_transmittance (lib/volumetric_occlusion.glsl), one invocation per input.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "occlusion_test_layout.h"
#include "lib/volumetric_occlusion.glsl"

layout(local_size_x = kOcclusionEvalGroupSize) in;

layout(scalar, set = 0, binding = kOcclusionEvalBindingInput) readonly buffer Input { OcclusionEvalIn inputs[]; };
layout(scalar, set = 0, binding = kOcclusionEvalBindingOutput) writeonly buffer Output { float outputs[]; };
layout(push_constant, scalar) uniform Push { OcclusionEvalPush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    OcclusionEvalIn v = inputs[i];
    outputs[i] = volumetric_transmittance(v.h, v.mu, v.density);
}
