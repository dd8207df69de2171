// Environment radiance for a direction: the GPU side of host/image/environment_radiance.cpp,
// which is its double-precision reference (tests/image/environment_gpu_test.cpp holds the two
// together). Conventions are in environment_layout.h.
//
// The includer may define, before including this file:
//   FG_ENVIRONMENT_PARAMS  an EnvironmentParams lvalue (e.g. push.environment); enables the
//                          one-argument environment_radiance(vec3 dir)
//   FG_ENVIRONMENT_KIND    a constant (typically the pass's kSpecEnvironmentKind
//                          specialization constant) used instead of params.kind, so the kinds
//                          a scene does not use compile away
#ifndef FG_ENVIRONMENT_GLSL
#define FG_ENVIRONMENT_GLSL
#include "bindings.h"
#include "environment_layout.h"

layout(set = 0, binding = kBindingEnvironmentMap) uniform samplerBuffer fg_environment_map;

// y: the unit direction's y. smoothstep(|y|) from the horizon colour to the zenith (above) or
// ground (below) colour: continuous with zero slope at the horizon, so no visible seam there.
vec3 environment_sky(EnvironmentParams env, float y) {
    float t = clamp(abs(y), 0.0, 1.0);
    float s = t * t * (3.0 - 2.0 * t);
    return mix(env.sky_horizon, y >= 0.0 ? env.sky_zenith : env.sky_ground, s);
}

// atan(t) for t in [0, 1] to a few ulps on any device (Vulkan lets the builtin be 4096 ulps
// off, about 1e-3 rad: most of a texel of an 8k map). One half-angle step,
// atan t = 2 atan(t / (1 + sqrt(1 + t^2))), brings t below tan(pi/8) = 0.4142, where the odd
// Taylor series up to t^15 is within 5e-8 relative.
float environment_atan01(float t) {
    float r = t / (1.0 + sqrt(1.0 + t * t));
    float r2 = r * r;
    float p = -1.0 / 15.0;
    p = 1.0 / 13.0 + r2 * p;
    p = -1.0 / 11.0 + r2 * p;
    p = 1.0 / 9.0 + r2 * p;
    p = -1.0 / 7.0 + r2 * p;
    p = 1.0 / 5.0 + r2 * p;
    p = -1.0 / 3.0 + r2 * p;
    return 2.0 * (r + r * r2 * p);
}

// atan2(y, x) for y >= 0, in [0, pi]; 0 for (0, 0).
float environment_atan2_upper(float y, float x) {
    float ax = abs(x);
    float lo = min(y, ax);
    float hi = max(y, ax);
    float a = hi > 0.0 ? environment_atan01(lo / hi) : 0.0;
    if (y > ax) a = 1.5707963267948966 - a;
    if (x < 0.0) a = 3.14159265358979324 - a;
    return a;
}

vec3 environment_map_texel(EnvironmentParams env, int i, int j) {
    return texelFetch(fg_environment_map, j * int(env.map_width) + i).rgb;
}

// d: any non-zero direction in the map's frame (atan2 of ratios needs no normalization).
vec3 environment_map(EnvironmentParams env, vec3 d) {
    const float inv_pi = 0.31830988618379067;
    // u = 0.5 + atan2(x, -z) / (2 pi); at the poles (x = z = 0) both sides use u = 0.5.
    float azimuth = environment_atan2_upper(abs(d.x), -d.z);
    float u = 0.5 + (d.x < 0.0 ? -azimuth : azimuth) * (0.5 * inv_pi);
    // atan2(|xz|, y) rather than acos(y): equal for unit d, but well conditioned at the poles.
    float v = environment_atan2_upper(length(d.xz), d.y) * inv_pi;
    int w = int(env.map_width);
    int h = int(env.map_height);
    float x = fract(u) * float(w) - 0.5;
    float y = v * float(h) - 0.5;
    float x0 = floor(x);
    float y0 = floor(y);
    float fx = x - x0;
    float fy = y - y0;
    int i0 = int(x0);
    int i1 = i0 + 1;
    if (i0 < 0) i0 += w; // wrap in u (x0 >= -1 because fract(u) >= 0)
    if (i1 >= w) i1 -= w;
    // The clamps keep every fetch inside the map even for a NaN direction.
    i0 = clamp(i0, 0, w - 1);
    i1 = clamp(i1, 0, w - 1);
    int j0 = clamp(int(y0), 0, h - 1);
    int j1 = clamp(int(y0) + 1, 0, h - 1);
    vec3 top = mix(environment_map_texel(env, i0, j0), environment_map_texel(env, i1, j0), fx);
    vec3 bottom = mix(environment_map_texel(env, i0, j1), environment_map_texel(env, i1, j1), fx);
    return mix(top, bottom, fy);
}

// Radiance arriving from direction `dir` (world space, any length > 0), intensity applied.
vec3 environment_radiance(EnvironmentParams env, vec3 dir) {
#ifdef FG_ENVIRONMENT_KIND
    uint kind = FG_ENVIRONMENT_KIND;
#else
    uint kind = env.kind;
#endif
    vec3 radiance;
    if (kind == kEnvironmentConstant) {
        radiance = env.constant_radiance;
    } else if (kind == kEnvironmentSky) {
        radiance = environment_sky(env, normalize(dir).y);
    } else {
        // Into the map's frame: R_y(-rotation) dir.
        vec3 d = vec3(env.cos_rotation * dir.x - env.sin_rotation * dir.z, dir.y,
                      env.sin_rotation * dir.x + env.cos_rotation * dir.z);
        radiance = environment_map(env, d);
    }
    return radiance * env.intensity;
}

#ifdef FG_ENVIRONMENT_PARAMS
vec3 environment_radiance(vec3 dir) { return environment_radiance(FG_ENVIRONMENT_PARAMS, dir); }
#endif

#endif
