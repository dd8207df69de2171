// Kajiya-Kay reference lobes (docs/model.md 1.4), for side-by-side comparison with the cone shell,
// in the canonical hair frame (z = tangent):
//   diffuse   sin theta(w) over the full sphere                     (mean over the sphere pi/4)
//   specular  max(0, cos(theta(w) - th_r))^n, th_r = pi - theta(V)  (the mirror cone of V)
// Sampling is uniform over the sphere (the [0, pi] cone shell with uniform xi1), pdf 1/(4 pi);
// use q = w / (mean pdf 4 pi) for the diffuse lobe, or the self-normalized estimator
// sum w L / sum w for either (the specular mean has no short closed form).
#ifndef FG_KAJIYA_KAY_GLSL
#define FG_KAJIYA_KAY_GLSL
#include "lib/cone_shell.glsl"

float kajiya_kay_diffuse_weight(vec3 w) {
    float r = length(w.xy);
    return r * inversesqrt(max(r * r + w.z * w.z, 1e-30));
}

// cos(theta(w) - th_r) with cos th_r = -cos theta(V), sin th_r = sin theta(V), raised to n.
float kajiya_kay_specular_weight(vec3 w, vec3 view_local, float exponent) {
    vec3 a = w * inversesqrt(max(dot(w, w), 1e-30));
    vec3 v = view_local * inversesqrt(max(dot(view_local, view_local), 1e-30));
    float c = length(a.xy) * length(v.xy) - a.z * v.z;
    return c > 0.0 ? pow(min(c, 1.0), exponent) : 0.0;
}

float kajiya_kay_diffuse_mean() { return 0.25 * kLobePi; }

// Uniform over the sphere.
vec3 kajiya_kay_sample(vec2 xi) { return cone_shell_direction(cone_shell_make(0.0, kLobePi), xi.x, xi.y); }
float kajiya_kay_pdf() { return 1.0 / (4.0 * kLobePi); }

#endif
