#version 460
// The grid layer's march (lib/layer_grid.glsl) for one ray per invocation: the optical depth
// the gather passes compute (before Omega and the scale), no early stop.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "occlusion_test_layout.h"
#include "lib/layer_grid.glsl"

layout(local_size_x = kOcclusionEvalGroupSize) in;

layout(scalar, set = 0, binding = kGridEvalBindingInput) readonly buffer Input { GridEvalIn inputs[]; };
layout(scalar, set = 0, binding = kGridEvalBindingOutput) writeonly buffer Output { float outputs[]; };
layout(set = 0, binding = kGridEvalBindingBricks) uniform usamplerBuffer bricks;
layout(set = 0, binding = kGridEvalBindingVoxels) uniform usamplerBuffer voxels;
layout(push_constant, scalar) uniform Push { GridEvalPush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    GridEvalIn v = inputs[i];
    vec3 q0 = (v.origin - push.grid_origin) * push.inv_voxel;
    outputs[i] = layer_grid_depth(bricks, voxels, q0, v.w, push.voxels, push.ball, v.start, 3.0e38);
}
