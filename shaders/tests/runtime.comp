#version 460
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "runtime_test_layout.h"

layout(local_size_x = kRuntimeTestGroupSize) in;
layout(constant_id = 0) const float OFFSET = 0.0;

layout(scalar, set = 0, binding = kRuntimeTestBindingInput) readonly buffer Input { float input_values[]; };
layout(set = 0, binding = kRuntimeTestBindingTexels) uniform samplerBuffer texels;
layout(scalar, set = 0, binding = kRuntimeTestBindingOutput) writeonly buffer Output { RuntimeTestOut outputs[]; };
layout(push_constant, scalar) uniform Push { RuntimeTestPush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    outputs[i].scaled = input_values[i] * push.scale + OFFSET;
    outputs[i].texel = texelFetch(texels, int(i));
    outputs[i].invocation = i;
}
