#version 460
// environment_radiance(dir) for every direction of a list. The FG_TEST_SPECIALIZED variant
// takes the kind from a specialization constant, as the render passes do.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "environment_eval_layout.h"

layout(local_size_x = kEnvironmentEvalGroupSize) in;

layout(scalar, set = 0, binding = kEnvironmentEvalBindingDirections) readonly buffer Directions { vec3 directions[]; };
layout(scalar, set = 0, binding = kEnvironmentEvalBindingRadiance) writeonly buffer Radiance { vec3 radiance[]; };
layout(push_constant, scalar) uniform Push { EnvironmentEvalPush push; };

#ifdef FG_TEST_SPECIALIZED
layout(constant_id = 0) const uint ENVIRONMENT_KIND = kEnvironmentSky;
#define FG_ENVIRONMENT_KIND ENVIRONMENT_KIND
#endif
#define FG_ENVIRONMENT_PARAMS push.env
#include "lib/environment.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    radiance[i] = environment_radiance(directions[i]);
}
