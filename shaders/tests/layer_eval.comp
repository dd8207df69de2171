#version 460
// The auto layer (lib/layer_density.glsl) at points on strands, one invocation per input: the
// same table fetch and transmittance the gather passes use (with push.near > 0 the hybrid's
// part beyond the near range, as hair_gather.glsl evaluates it).
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "occlusion_test_layout.h"
#include "lib/layer_density.glsl"

layout(local_size_x = kOcclusionEvalGroupSize) in;

layout(scalar, set = 0, binding = kLayerEvalBindingInput) readonly buffer Input { LayerEvalIn inputs[]; };
layout(scalar, set = 0, binding = kLayerEvalBindingOutput) writeonly buffer Output { float outputs[]; };
layout(set = 0, binding = kLayerEvalBindingTable) uniform samplerBuffer table;
layout(push_constant, scalar) uniform Push { LayerEvalPush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    LayerEvalIn v = inputs[i];
    LayerColumn c = layer_column_of_strand(table, v.strand, v.h);
    float mu = dot(v.w, v.n_o);
    outputs[i] = push.near > 0.0
        ? layer_transmittance_beyond(table, v.strand, c, v.h, v.w, mu, push.near, push.scale)
        : layer_transmittance(c, v.w, mu, push.scale);
}
