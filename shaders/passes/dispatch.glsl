// Which item an invocation of a render pass handles. Dispatches larger than the device's
// per-dimension workgroup limit (65535 on lavapipe) come as a 2D grid, read here as one linear
// range; `stride` interleaves the groups (interleaved_group) or is 1. Host side: Pass::dispatch.
// Needs render_layout.h (kRenderGroupSize).
#ifndef FG_DISPATCH_GLSL
#define FG_DISPATCH_GLSL

// Workgroups of a dispatch are split statically across lavapipe's threads; visiting them in a
// strided order spreads uneven work (front vs back of the fur) over every thread.
// (Integer division is scalar on lavapipe, and a 64-bit one is dearer still: the same value in
// 32 bits where the product fits, none for stride 1, since group < group_count.)
uint interleaved_group(uint group, uint group_count, uint stride) {
    if (stride == 1u) return group;
    if (group_count <= 65536u && stride <= 65536u) return (group * stride) % group_count;
    return uint((uint64_t(group) * uint64_t(stride)) % uint64_t(group_count));
}

uint pass_item(uint stride) {
    uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
    uint groups = gl_NumWorkGroups.x * gl_NumWorkGroups.y;
    // kRenderGroupSize, not gl_WorkGroupSize: this file is included before local_size is declared.
    return interleaved_group(group, groups, stride) * kRenderGroupSize + gl_LocalInvocationID.x;
}

#endif
