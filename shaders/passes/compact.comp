#version 460
// Pass 4: compaction. Every requested cache entry is appended to the gather list. The list's
// order varies with thread timing, but each entry's value depends only on the entry, so the
// image does not.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "render_layout.h"
#include "dispatch.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(scalar, set = 0, binding = kBindingRequests) readonly buffer Requests { uint requests[]; };
layout(scalar, set = 0, binding = kBindingGatherList) buffer GatherList {
    GatherListHeader header;
    uint entries[];
};
layout(push_constant, scalar) uniform Push { PassPush push; };

void main() {
    uint e = pass_item(1u);
    if (e >= push.item_count) return;
    if (requests[e] == 0u) return;
    uint slot = atomicAdd(header.count, 1u);
    entries[slot] = e;
}
