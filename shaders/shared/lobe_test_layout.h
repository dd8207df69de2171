// Layouts of the lobe library's test programs (shaders/tests/lobe_eval.comp, frame_eval.comp,
// strand_samples_eval.comp, lobe_math_eval.comp), read back by tests/model/*_test.cpp and
// checked against the double-precision reference in host/model/.
#ifndef FG_LOBE_TEST_LAYOUT_H
#define FG_LOBE_TEST_LAYOUT_H
#include "host_device.h"
#include "lobe_layout.h"

FG_BEGIN_NAMESPACE

// ---- lobe_eval.comp: one invocation per (record, sample) -------------------------------------
FG_CONST uint kLobeEvalGroupSize = 64;
FG_CONST uint kLobeEvalBindingRecords = 0; // storage LobeEvalRecord[]
FG_CONST uint kLobeEvalBindingOutput = 1;  // storage LobeEvalOut[] (vec4 dir, xi1 if COMPACT)

// LobeEvalRecord::shell_mode
FG_CONST uint kLobeEvalShellBounds = 0;   // cone_shell_make(th_min, th_max)
FG_CONST uint kLobeEvalShellSpecular = 1; // cone_shell_specular(view, shift, half_width)
// LobeEvalRecord::lobe: kLobeDiffuse, kLobeSpecular, or a Kajiya-Kay lobe (uniform sphere)
FG_CONST uint kLobeEvalKajiyaKayDiffuse = 2;
FG_CONST uint kLobeEvalKajiyaKaySpecular = 3;
// LobeEvalRecord::xi_mode
FG_CONST uint kLobeEvalXiExplicit = 0; // (xi1, xi2) of the record
FG_CONST uint kLobeEvalXiHashed = 1;   // strand_hash_xi(seed, sample)
FG_CONST uint kLobeEvalXiStrand = 2;   // strand_sample(strand_sample_set(seed, 0, set_size), sample)

struct LobeEvalRecord {
    vec3 view;        // to the viewer, hair frame (specular shells, Kajiya-Kay specular)
    float shift;      // radians
    float half_width; // radians
    float th_min;
    float th_max;
    float exponent;   // Kajiya-Kay specular
    float xi1;
    float xi2;
    uint shell_mode;
    uint lobe;
    uint importance;  // 1: raised-triangular xi1
    uint xi_mode;
    uint seed;
    uint set_size;
};
FG_CHECK_SIZE(LobeEvalRecord, 64);
FG_CHECK_OFFSET(LobeEvalRecord, shell_mode, 40);

struct LobeEvalPush {
    uint record_count;
    uint samples_per_record;
};
FG_CHECK_SIZE(LobeEvalPush, 8);

struct LobeEvalOut {
    vec3 dir;            // unit, hair frame
    float xi1;           // xi1 after the warp: the position across the shell
    float pdf_xi1;
    float pdf;           // solid-angle pdf (cone_shell_pdf; Kajiya-Kay 1 / 4 pi)
    float weight;        // the lobe's weight at dir
    float sample_weight; // q (cone shell); weight / (mean pdf) for Kajiya-Kay diffuse
    float th_min;        // the shell as the GLSL built it
    float th_max;
    float solid_angle;
    float mean;          // cone_shell_mean_weight
};
FG_CHECK_SIZE(LobeEvalOut, 48);
FG_CHECK_OFFSET(LobeEvalOut, weight, 24);

// ---- frame_eval.comp: one invocation per strand -----------------------------------------------
FG_CONST uint kFrameEvalGroupSize = 32;
FG_CONST uint kFrameEvalBindingStrands = 0; // storage FrameEvalStrand[]
FG_CONST uint kFrameEvalBindingPoints = 1;  // storage vec3[]
FG_CONST uint kFrameEvalBindingFrames = 2;  // storage FrameEvalOut[], one per point

struct FrameEvalStrand {
    vec3 x0; // skin surface tangent at the root
    uint first;
    uint count;
};
FG_CHECK_SIZE(FrameEvalStrand, 20);

struct FrameEvalOut {
    vec3 t;
    vec3 x;
    vec3 y;
};
FG_CHECK_SIZE(FrameEvalOut, 36);

struct FrameEvalPush {
    uint strand_count;
};
FG_CHECK_SIZE(FrameEvalPush, 4);

// ---- strand_samples_eval.comp: one invocation per query ---------------------------------------
FG_CONST uint kStrandSampleEvalGroupSize = 64;
FG_CONST uint kStrandSampleEvalBindingQueries = 0; // storage StrandSampleQuery[]
FG_CONST uint kStrandSampleEvalBindingOutput = 1;  // storage StrandSampleOut[]

struct StrandSampleQuery {
    uint strand;
    uint stream;
    uint n;
    uint index;         // sample index in the set
    uint shading_point; // which shading point asks (must not matter)
};
FG_CHECK_SIZE(StrandSampleQuery, 20);

struct StrandSampleOut {
    uvec2 fixed_point; // strand_sample_fixed
    vec2 xi;           // strand_sample
    uint hash;         // strand_hash(strand)
    uint permuted;     // strand_permute(index, n, strand)
    uint m;            // the set's grid
    uint k;
};
FG_CHECK_SIZE(StrandSampleOut, 32);

struct StrandSamplePush {
    uint count;
};
FG_CHECK_SIZE(StrandSamplePush, 4);

// ---- lobe_math_eval.comp: the library's scalar functions, one invocation per input -------------
FG_CONST uint kLobeMathGroupSize = 64;
FG_CONST uint kLobeMathBindingInput = 0;  // storage vec2[] (a, b)
FG_CONST uint kLobeMathBindingOutput = 1; // storage LobeMathOut[]

struct LobeMathOut {
    float sin_a;   // lobe_sincos(a)
    float cos_a;
    float sin_turns; // lobe_sincos_turns(a)
    float cos_turns;
    float atan2_ba;  // lobe_atan2_upper(b, a) (b >= 0)
    float warp;      // raised_triangular_warp(a)
    float pdf;       // raised_triangular_pdf(a)
    float cdf;       // raised_triangular_cdf(a)
};
FG_CHECK_SIZE(LobeMathOut, 32);

struct LobeMathPush {
    uint count;
};
FG_CHECK_SIZE(LobeMathPush, 4);

FG_END_NAMESPACE
#endif
