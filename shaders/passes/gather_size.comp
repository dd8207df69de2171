#version 460
// Pass 4b: turns the gather list's count into the indirect dispatch size of the gather pass.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "render_layout.h"

layout(local_size_x = 1) in;
layout(scalar, set = 0, binding = kBindingGatherList) buffer GatherList {
    GatherListHeader header;
    uint entries[];
};

void main() {
    header.groups_x = (header.count + kRenderGroupSize - 1u) / kRenderGroupSize;
    header.groups_y = 1u;
    header.groups_z = 1u;
}
