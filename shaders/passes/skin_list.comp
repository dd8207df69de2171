#version 460
// Pass 5a: the skin list. Every camera sample whose visibility record is skin (after the hair
// raster) is appended to the list the skin shading pass runs over: a few thousand of a frame's
// million samples on a furred model, and an invocation that only finds hair still costs lavapipe
// most of a big shader's set-up. The order varies with thread timing; each sample's shading
// depends only on the sample, so the image does not.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "render_layout.h"
#include "dispatch.glsl"
#include "visibility_record.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(set = 0, binding = kBindingSamplesTexel) uniform usamplerBuffer sample_records;
layout(scalar, set = 0, binding = kBindingSkinList) buffer SkinList {
    GatherListHeader header;
    uint skin_samples[];
};
layout(push_constant, scalar) uniform Push { PassPush push; };

void main() {
    uint index = pass_item(1u);
    if (index >= push.item_count) return;
    uint primitive = record_primitive(texelFetch(sample_records, int(index)).xy);
    if (!primitive_is_skin(primitive)) return;
    skin_samples[atomicAdd(header.count, 1u)] = index;
}
