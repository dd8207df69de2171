// Layout of tests/environment_eval.comp: environment_radiance() of lib/environment.glsl for a
// list of directions, compared on the host with its C++ reference.
#ifndef FG_ENVIRONMENT_EVAL_LAYOUT_H
#define FG_ENVIRONMENT_EVAL_LAYOUT_H
#include "bindings.h"
#include "environment_layout.h"

FG_BEGIN_NAMESPACE

FG_CONST uint kEnvironmentEvalGroupSize = 64;
FG_CONST uint kEnvironmentEvalBindingDirections = 0; // storage buffer of vec3 (any length > 0)
FG_CONST uint kEnvironmentEvalBindingRadiance = 1;   // storage buffer of vec3, written

struct EnvironmentEvalPush {
    EnvironmentParams env;
    uint count;
};
FG_CHECK_SIZE(EnvironmentEvalPush, 84);

FG_END_NAMESPACE
#endif
