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

// shaders/tests/layer_eval.comp: the auto layer (lib/layer_density.glsl) at a strand's point,
// for tests/render/layer_known_answer_test.cpp.
FG_CONST uint kLayerEvalBindingInput = 0;  // storage LayerEvalIn[]
FG_CONST uint kLayerEvalBindingOutput = 1; // storage float[]: the transmittance
FG_CONST uint kLayerEvalBindingTable = 2;  // texel RGBA32F: the strand layer table

struct LayerEvalIn {
    vec3 w;      // unit ray direction
    float h;     // normalized height on the strand
    vec3 n_o;    // the strand's occlusion normal
    uint strand;
};
FG_CHECK_SIZE(LayerEvalIn, 32);

struct LayerEvalPush {
    uint count;
    float scale; // density_scale
    float near;  // > 0: the hybrid's far part beyond this many layer thicknesses
};
FG_CHECK_SIZE(LayerEvalPush, 12);

// The grid layer's march (lib/layer_grid.glsl), shaders/tests/layer_grid_eval.comp: the
// optical depth along w from origin (the grid's coordinates), past `start` voxels.
FG_CONST uint kGridEvalBindingInput = 0;  // storage GridEvalIn[]
FG_CONST uint kGridEvalBindingOutput = 1; // storage float[]: the optical depth
FG_CONST uint kGridEvalBindingBricks = 2; // texel R32UI (kBindingLayerBricks' data)
FG_CONST uint kGridEvalBindingVoxels = 3; // texel RGBA32UI (kBindingLayerVoxels' data)

struct GridEvalIn {
    vec3 origin;
    float start; // voxels
    vec3 w;      // unit
    float pad;
};
FG_CHECK_SIZE(GridEvalIn, 32);

struct GridEvalPush {
    vec3 grid_origin;
    float inv_voxel;
    uvec3 voxels;
    uint count;
    vec4 ball; // OcclusionGrid::ball
};
FG_CHECK_SIZE(GridEvalPush, 48);

FG_END_NAMESPACE
#endif
