// Layout of shaders/tests/occlusion_eval.comp: lib/volumetric_occlusion.glsl evaluated on the
// test device, checked against host/model/volumetric_occlusion_ref.h by
// tests/stress/occlusion_precision_test.cpp.
#ifndef FG_OCCLUSION_TEST_LAYOUT_H
#define FG_OCCLUSION_TEST_LAYOUT_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

FG_CONST uint kOcclusionEvalGroupSize = 64;
FG_CONST uint kOcclusionEvalBindingInput = 0;  // storage OcclusionEvalIn[]
FG_CONST uint kOcclusionEvalBindingOutput = 1; // storage float[]: the transmittance

struct OcclusionEvalIn {
    float h;       // normalized height
    float mu;      // cosine to N_O
    float density; // optical depth of the layer
    float pad;
};
FG_CHECK_SIZE(OcclusionEvalIn, 16);

struct OcclusionEvalPush {
    uint count;
};
FG_CHECK_SIZE(OcclusionEvalPush, 4);

FG_END_NAMESPACE
#endif
