// The cone-shell lobes (docs/model.md 1.2, 1.3): direction sampling in the canonical hair frame
// (z = unit hair tangent T, root to tip), the shell's solid angle, the diffuse and specular
// weights, their analytic means, and the specular shell on the view's mirror cone.
//
// Numerics. Everything is float and never NaN for finite inputs:
// - The three equations of the sketch are evaluated through 1 - z and 1 + z, each a sum of
//   non-negative terms (1 - z = (1 - cos th_min) + (1 - xi1) (cos th_min - cos th_max)), so the
//   direction keeps full relative precision near both poles and for widths down to 1e-6 rad,
//   and its polar angle leaves [th_min, th_max] by no more than the rounding of a float unit
//   vector and of th_mid: 2u (1 + th_max), u = 2^-24 (tests/model/cone_shell_test.cpp).
//   cos th_min - cos th_max is 2 sin(th_mid) sin(h): no cancellation for thin shells.
// - Bounds and weights use the device-independent sin/cos/atan below, accurate to a few ulps
//   (GLSL's builtins only promise 2^-11 absolute for sin/cos, useless for a 1e-6 rad shell).
//
// Estimators (docs/model.md 1.3: L_lobe = Int w L V dw / Int w dw over the shell). Draw u in [0,1)
// with density p(u) (1 for uniform, raised_triangular.glsl for importance sampling), take
// w_i = cone_shell_direction(s, u, xi2) and the sample weight
//     q_i = cone_shell_sample_weight(s, lobe, w_i, p(u)) = w(w_i) / (mean(w) p(u)),
// mean(w) = Int w dw / Omega in closed form. Then both
//     sum_i q_i L_i V_i / n                 (unbiased: E[q L V] = L_lobe)
//     sum_i q_i L_i V_i / sum_i q_i         (self-normalized: consistent, exactly 1 in a furnace)
// converge to L_lobe. Thin shells (h <= kConeShellThinHalfWidth, th_min == th_max included):
// Omega -> 0 and the weight is a delta on the cone, so q_i = 1 for every sample and both
// estimators average L V over the cone, the h -> 0 limit of L_lobe.
//
// Specular weight, our reading of the sketch's "linearly zero-tapered cos phi":
// w_s = cos(phi) * max(0, 1 - |phi| / h), phi = theta(w) - th_mid: cos(phi) times a tent that
// is 1 on the mid cone and 0 on both bounds.
//
// Weights are meant for directions in the shell (what the sampler returns); they do not test
// membership, so a sample one rounding outside the shell keeps its (near-zero) weight.
#ifndef FG_CONE_SHELL_GLSL
#define FG_CONE_SHELL_GLSL
#include "lobe_layout.h"

const float kLobePi = 3.14159265358979323846;     // rounds to 3.14159274, just above pi
const float kLobeHalfPi = 1.57079632679489661923;
const float kLobeTwoPi = 6.28318530717958647692;

// ---- device-independent trig ------------------------------------------------------------------

// sin and cos of r, |r| <= pi/4: Taylor polynomials, truncation < 2e-9 (below half an ulp).
void lobe_sincos_reduced(float r, out float s, out float c) {
    float r2 = r * r;
    s = r + r * r2 * (-1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0))));
    c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0 +
                                                               r2 * (-1.0 / 3628800.0)))));
}

// Quadrant q (0..3) of the reduced argument: (sin, cos) of r + q pi/2.
void lobe_sincos_quadrant(int q, float rs, float rc, out float s, out float c) {
    q &= 3;
    s = (q == 0) ? rs : (q == 1) ? rc : (q == 2) ? -rs : -rc;
    c = (q == 0) ? rc : (q == 1) ? -rs : (q == 2) ? -rc : rs;
}

// sin and cos of x radians, |x| <= 64. Three-part Cody-Waite reduction by pi/2: P1 has 8
// significant bits and P2 12, so k P1 and k P2 are exact for |k| <= 41 and x - k P1 is exact
// (Sterbenz): the reduction does not depend on whether the compiler contracts into fma (the
// polynomials may round differently by an ulp across devices; only the integer strand samples
// are promised bit-identical).
void lobe_sincos(float x, out float s, out float c) {
    const float kP1 = 1.5703125;                // 201/128
    const float kP2 = 4.838705062866211e-4;     // 0x39fdb000
    const float kP3 = -4.371138828673793e-8;    // pi/2 - P1 - P2, rounded
    float k = floor(x * (2.0 / kLobePi) + 0.5);
    float r = ((x - k * kP1) - k * kP2) - k * kP3;
    float rs, rc;
    lobe_sincos_reduced(r, rs, rc);
    lobe_sincos_quadrant(int(k), rs, rc, s, c);
}

// sin and cos of 2 pi t (t in turns). For t = i 2^-24 (every canonical sample) the reduction
// t - k/4 is exact, so the azimuth is off by one rounding of 2 pi f, |f| <= 1/8, at most.
void lobe_sincos_turns(float t, out float s, out float c) {
    float k = floor(4.0 * t + 0.5);
    float f = t - 0.25 * k;
    float rs, rc;
    lobe_sincos_reduced(kLobeTwoPi * f, rs, rc);
    lobe_sincos_quadrant(int(k), rs, rc, s, c);
}

// atan(t) for 0 <= t <= tan(pi/8): Taylor to t^17, truncation < 3e-9.
float lobe_atan_reduced(float t) {
    float t2 = t * t;
    float p = 1.0 / 17.0;
    p = 1.0 / 15.0 - t2 * p;
    p = 1.0 / 13.0 - t2 * p;
    p = 1.0 / 11.0 - t2 * p;
    p = 1.0 / 9.0 - t2 * p;
    p = 1.0 / 7.0 - t2 * p;
    p = 1.0 / 5.0 - t2 * p;
    p = 1.0 / 3.0 - t2 * p;
    return t - t * t2 * p;
}

// The angle of (x, y) for y >= 0, in [0, pi]: atan2(y, x) to a few ulps. (0, 0) gives 0.
float lobe_atan2_upper(float y, float x) {
    float ax = abs(x);
    float lo = min(ax, y), hi = max(ax, y);
    float t = hi > 0.0 ? lo / hi : 0.0; // in [0, 1]
    float a;
    if (t > 0.41421356) // tan(pi/8): atan t = pi/4 + atan((t - 1) / (t + 1))
        a = 0.78539816339744831 - lobe_atan_reduced((1.0 - t) / (1.0 + t));
    else
        a = lobe_atan_reduced(t);
    if (y > ax) a = kLobeHalfPi - a;
    if (x < 0.0) a = kLobePi - a;
    return a;
}

// ---- the shell ---------------------------------------------------------------------------------

struct ConeShell {
    float th_min, th_max; // clamped: 0 <= th_min <= th_max <= kLobePi
    float th_mid, h;      // (th_min + th_max) / 2, (th_max - th_min) / 2
    float cos_mid, sin_mid;
    float om_min;         // 1 - cos(th_min) = 2 sin^2(th_min / 2)
    float op_max;         // 1 + cos(th_max) = 2 cos^2(th_max / 2)
    float dcos;           // cos(th_min) - cos(th_max) = 2 sin(th_mid) sin(h) >= 0
    bool thin;            // h <= kConeShellThinHalfWidth: the weights are a delta on th_mid
};

// The shell between th_min and th_max (radians from the tangent). Bounds are clamped to
// [0, pi] and th_max to >= th_min (swapped bounds give a thin shell at th_min); a NaN th_min
// counts as 0, a NaN th_max as th_min.
ConeShell cone_shell_make(float th_min, float th_max) {
    ConeShell s;
    s.th_min = th_min > 0.0 ? min(th_min, kLobePi) : 0.0;
    s.th_max = th_max > s.th_min ? min(th_max, kLobePi) : s.th_min;
    s.th_mid = 0.5 * (s.th_min + s.th_max);
    s.h = 0.5 * (s.th_max - s.th_min);
    lobe_sincos(s.th_mid, s.sin_mid, s.cos_mid);
    float sh, ch;
    lobe_sincos(s.h, sh, ch);
    s.dcos = max(0.0, 2.0 * max(0.0, s.sin_mid) * sh);
    float a, b;
    lobe_sincos(0.5 * s.th_min, a, b);
    s.om_min = 2.0 * a * a;
    lobe_sincos(0.5 * s.th_max, a, b);
    s.op_max = 2.0 * b * b;
    s.thin = s.h <= kConeShellThinHalfWidth;
    return s;
}

// The angle of w from the tangent (z), in [0, pi], for any non-zero w.
float cone_shell_theta(vec3 w) { return lobe_atan2_upper(length(w.xy), w.z); }

// The specular shell of docs/model.md 1.3: centred on the view's mirror cone th = pi - theta(V),
// plus `shift` (radians, the longitudinal shift), half-width `half_width`, clamped to [0, pi]
// (a clamped shell is narrower and its th_mid moves with the clamp). view_local: the direction
// to the viewer in the hair frame (any length).
ConeShell cone_shell_specular(vec3 view_local, float shift, float half_width) {
#ifdef FG_PLANTED_BUG_SPECULAR_SIGN
    // TEST ONLY (tests/golden/golden_test.cpp): a deliberate bug, the shift's sign flipped, which
    // the golden comparison must catch. No product program defines it.
    shift = -shift;
#endif
    float mid = kLobePi - cone_shell_theta(view_local) + shift;
    float hw = max(half_width, 0.0);
    return cone_shell_make(mid - hw, mid + hw);
}

// Omega = 2 pi (cos th_min - cos th_max); 0 for th_min == th_max.
float cone_shell_solid_angle(ConeShell s) { return kLobeTwoPi * s.dcos; }

// The sketch's three equations: z = cos th_max + xi1 (cos th_min - cos th_max),
// (x, y) = sqrt(1 - z^2) (cos 2 pi xi2, sin 2 pi xi2). Unit length to a few ulps, polar angle
// in [th_min, th_max] to the rounding of a float unit vector, for any xi1, xi2 in [0, 1].
vec3 cone_shell_direction(ConeShell s, float xi1, float xi2) {
    float u = clamp(xi1, 0.0, 1.0);
    float omz = s.om_min + (1.0 - u) * s.dcos; // 1 - z >= 1 - cos th_min
    float opz = s.op_max + u * s.dcos;         // 1 + z >= 1 + cos th_max
    float z = omz <= opz ? 1.0 - omz : opz - 1.0;
    float r = sqrt(omz * opz);                 // sin theta, full relative precision
    float sa, ca;
    lobe_sincos_turns(xi2, sa, ca);
    return vec3(r * ca, r * sa, z);
}

// cos(phi) and sin(phi), phi = theta(w) - th_mid, without an angle: the angle-difference
// identities on (|w.xy|, w.z) / |w|.
vec2 cone_shell_cos_sin_phi(ConeShell s, vec3 w) {
    float r = length(w.xy);
    float inv = inversesqrt(max(r * r + w.z * w.z, 1e-30));
    r *= inv;
    float z = w.z * inv;
    return vec2(z * s.cos_mid + r * s.sin_mid, r * s.cos_mid - z * s.sin_mid);
}

// w_d = max(0, cos phi). 1 on a thin shell (the delta's value on its cone).
float cone_shell_diffuse_weight(ConeShell s, vec3 w) {
    if (s.thin) return 1.0;
    return max(0.0, cone_shell_cos_sin_phi(s, w).x);
}

// w_s = cos(phi) max(0, 1 - |phi| / h). 1 on a thin shell.
float cone_shell_specular_weight(ConeShell s, vec3 w) {
    if (s.thin) return 1.0;
    vec2 cs = cone_shell_cos_sin_phi(s, w);
    float abs_phi = lobe_atan2_upper(abs(cs.y), cs.x);
    return max(0.0, cs.x) * max(0.0, 1.0 - abs_phi / s.h);
}

float cone_shell_weight(ConeShell s, uint lobe, vec3 w) {
    return lobe == kLobeSpecular ? cone_shell_specular_weight(s, w) : cone_shell_diffuse_weight(s, w);
}

// mean(w) = Int_shell w dw / Omega in closed form (the sin(th_mid) factors cancel):
//   diffuse   Int w_d dw = 2 pi sin(th_mid) (h + sin h cos h)   -> (h + sin h cos h) / (2 sin h)
//   specular  Int w_s dw = pi sin(th_mid) (h + sin^2 h / h)     -> (h^2 + sin^2 h) / (4 h sin h)
// Thin shells: 1 (their sample weights are 1). Both ratios are sums of positive terms over a
// product: no cancellation as h -> 0, where they tend to 1 and 1/2.
float cone_shell_mean_weight(ConeShell s, uint lobe) {
    if (s.thin) return 1.0;
    float sh, ch;
    lobe_sincos(s.h, sh, ch);
    if (lobe == kLobeSpecular) return (s.h * s.h + sh * sh) / (4.0 * s.h * sh);
    return (s.h + sh * ch) / (2.0 * sh);
}

// Solid-angle pdf of a direction drawn with xi1-density pdf_xi1: pdf_xi1 / Omega. A thin shell
// is a delta (Omega = 0): 0 is returned; estimators use cone_shell_sample_weight instead.
float cone_shell_pdf(ConeShell s, float pdf_xi1) {
    float omega = cone_shell_solid_angle(s);
    return omega > 0.0 ? pdf_xi1 / omega : 0.0;
}

// q = w(w) / (mean(w) pdf_xi1): the per-sample factor of both estimators above. 1 when thin.
float cone_shell_sample_weight(ConeShell s, uint lobe, vec3 w, float pdf_xi1) {
    if (s.thin) return 1.0;
    return cone_shell_weight(s, lobe, w) / (cone_shell_mean_weight(s, lobe) * pdf_xi1);
}

#endif
