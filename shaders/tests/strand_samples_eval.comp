#version 460
// Canonical strand samples of strand_samples.glsl, one query per invocation.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "lobe_test_layout.h"
#include "lib/strand_samples.glsl"

layout(local_size_x = kStrandSampleEvalGroupSize) in;

layout(scalar, set = 0, binding = kStrandSampleEvalBindingQueries) readonly buffer Queries { StrandSampleQuery queries[]; };
layout(scalar, set = 0, binding = kStrandSampleEvalBindingOutput) writeonly buffer Output { StrandSampleOut outputs[]; };
layout(push_constant, scalar) uniform Push { StrandSamplePush push; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    StrandSampleQuery q = queries[i];
    StrandSampleSet set = strand_sample_set(q.strand, q.stream, q.n);
    StrandSampleOut o;
    o.fixed_point = strand_sample_fixed(set, q.index);
    o.xi = strand_sample(set, q.index);
    o.hash = strand_hash(q.strand);
    o.permuted = strand_permute(q.index, q.n, q.strand);
    o.m = set.m;
    o.k = set.k;
    outputs[i] = o;
}
