// The hair lobe library in one include: cone-shell lobes, raised-triangular importance
// sampling, Kajiya-Kay reference lobes, rotation-minimizing frames, canonical strand samples;
// and the sampling loop a gather pass runs:
//
//   HairFrame f = ...;                                  // the shading point's frame
//   ConeShellLobe lobe = cone_shell_lobe(cone_shell_make(th_min, th_max), kLobeDiffuse, true);
//   // or cone_shell_lobe(cone_shell_specular(frame_to_local(f, V), shift, half_width), ...)
//   StrandSampleSet set = strand_sample_set(strand_id, kStrandStreamDiffuse, rays);
//   float sum = 0.0, sum_q = 0.0;
//   for (uint i = 0u; i < rays; ++i) {
//       LobeSample ls = cone_shell_lobe_sample(lobe, strand_sample(set, i));
//       vec3 w = frame_to_world(f, ls.dir);
//       sum += ls.weight * radiance(w) * visibility(w);
//       sum_q += ls.weight;
//   }
//   L_lobe = sum / sum_q;   // self-normalized (exact furnace), or sum / float(rays) (unbiased)
#ifndef FG_LOBES_GLSL
#define FG_LOBES_GLSL
#include "lib/cone_shell.glsl"
#include "lib/raised_triangular.glsl"
#include "lib/kajiya_kay.glsl"
#include "lib/frame.glsl"
#include "lib/strand_samples.glsl"

// A lobe ready to sample: its shell, which lobe, the sampler, and 1 / mean(w) precomputed.
struct ConeShellLobe {
    ConeShell shell;
    uint lobe;       // kLobeDiffuse or kLobeSpecular
    bool importance; // raised-triangular xi1 (docs/model.md 1.4: on for diffuse, optional specular)
    float inv_mean;  // 1 / cone_shell_mean_weight
};

ConeShellLobe cone_shell_lobe(ConeShell s, uint lobe, bool importance) {
    ConeShellLobe l;
    l.shell = s;
    l.lobe = lobe;
    l.importance = importance;
    l.inv_mean = 1.0 / cone_shell_mean_weight(s, lobe);
    return l;
}

struct LobeSample {
    vec3 dir;      // unit, in the hair frame (z = tangent)
    float weight;  // q = w(dir) / (mean(w) p(xi1)); 1 on a thin shell
    float pdf_xi1; // p(xi1) of the warped xi1 (1 when uniform)
};

LobeSample cone_shell_lobe_sample(ConeShellLobe l, vec2 xi) {
    LobeSample ls;
    float u = l.importance ? raised_triangular_warp(xi.x) : xi.x;
    ls.pdf_xi1 = l.importance ? raised_triangular_pdf(u) : 1.0;
    ls.dir = cone_shell_direction(l.shell, u, xi.y);
    ls.weight = l.shell.thin ? 1.0 : cone_shell_weight(l.shell, l.lobe, ls.dir) * l.inv_mean / ls.pdf_xi1;
    return ls;
}

#endif
