#version 460
// The lobe library under test: for record r and sample j, build the record's shell, draw xi
// (explicit, hashed or from a canonical strand set), sample the lobe, write direction, weights
// and pdfs. LOBE_EVAL_COMPACT writes only (dir, xi1) for the large chi-square batches.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#include "lobe_test_layout.h"
#include "lib/lobes.glsl"

#ifndef LOBE_EVAL_COMPACT
#define LOBE_EVAL_COMPACT 0
#endif

layout(local_size_x = kLobeEvalGroupSize) in;

layout(scalar, set = 0, binding = kLobeEvalBindingRecords) readonly buffer Records { LobeEvalRecord records[]; };
#if LOBE_EVAL_COMPACT
layout(scalar, set = 0, binding = kLobeEvalBindingOutput) writeonly buffer Output { vec4 outputs[]; };
#else
layout(scalar, set = 0, binding = kLobeEvalBindingOutput) writeonly buffer Output { LobeEvalOut outputs[]; };
#endif
layout(push_constant, scalar) uniform Push { LobeEvalPush push; };

void main() {
    uint g = gl_GlobalInvocationID.x;
    uint spr = push.samples_per_record;
    uint r = g / spr;
    uint j = g % spr;
    if (r >= push.record_count) return;
    LobeEvalRecord rec = records[r];

    vec2 xi;
    if (rec.xi_mode == kLobeEvalXiHashed)
        xi = strand_hash_xi(rec.seed, j);
    else if (rec.xi_mode == kLobeEvalXiStrand)
        xi = strand_sample(strand_sample_set(rec.seed, kStrandStreamDiffuse, rec.set_size), j % rec.set_size);
    else
        xi = vec2(rec.xi1, rec.xi2);

    ConeShell s = rec.shell_mode == kLobeEvalShellSpecular
                      ? cone_shell_specular(rec.view, rec.shift, rec.half_width)
                      : cone_shell_make(rec.th_min, rec.th_max);

    vec3 dir;
    float u = xi.x, pdf_xi1 = 1.0, pdf, weight, q, mean;
    if (rec.lobe == kLobeEvalKajiyaKayDiffuse || rec.lobe == kLobeEvalKajiyaKaySpecular) {
        dir = kajiya_kay_sample(xi);
        pdf = kajiya_kay_pdf();
        mean = rec.lobe == kLobeEvalKajiyaKayDiffuse ? kajiya_kay_diffuse_mean() : 1.0;
        weight = rec.lobe == kLobeEvalKajiyaKayDiffuse
                     ? kajiya_kay_diffuse_weight(dir)
                     : kajiya_kay_specular_weight(dir, rec.view, rec.exponent);
        q = weight / mean;
    } else {
        ConeShellLobe lobe = cone_shell_lobe(s, rec.lobe, rec.importance != 0u);
        LobeSample ls = cone_shell_lobe_sample(lobe, xi);
        u = lobe.importance ? raised_triangular_warp(xi.x) : xi.x;
        dir = ls.dir;
        pdf_xi1 = ls.pdf_xi1;
        pdf = cone_shell_pdf(s, pdf_xi1);
        weight = cone_shell_weight(s, rec.lobe, dir);
        q = ls.weight;
        mean = cone_shell_mean_weight(s, rec.lobe);
        // The standalone sample weight must agree with the lobe sampler's (which multiplies by a
        // precomputed 1 / mean: two roundings apart).
        if (abs(cone_shell_sample_weight(s, rec.lobe, dir, pdf_xi1) - q) > 2.4e-7 * q) q = -1.0;
    }
#if LOBE_EVAL_COMPACT
    outputs[g] = vec4(dir, u);
#else
    LobeEvalOut o;
    o.dir = dir;
    o.xi1 = u;
    o.pdf_xi1 = pdf_xi1;
    o.pdf = pdf;
    o.weight = weight;
    o.sample_weight = q;
    o.th_min = s.th_min;
    o.th_max = s.th_max;
    o.solid_angle = cone_shell_solid_angle(s);
    o.mean = mean;
    outputs[g] = o;
#endif
}
