// Ray helpers shared by the BVH traversals: the conservative slab test and robust ray origins.
// C++ twins: host/bvh/ray.h (safe_inverse, ray_box_entry, line_offset) and host/bvh/ray_offset.h.
//
//   vec3  offset_ray_origin(vec3 p, vec3 n)
//         p moved off a surface along its unit geometric normal n (on the side the ray leaves
//         to) by 256 ulps per unit of n, or 1/65536 within 1/32 of the origin (Waechter and
//         Binder, Ray Tracing Gems ch. 6). Use it for every ray that starts on the skin.
//   vec3  safe_inverse(vec3 d)
//   float ray_box_entry(vec3 origin, vec3 inv_dir, float tmax, vec3 lo, vec3 hi)
//         entry distance clipped to [0, tmax], or kRayInfinity on a miss.
//   vec3  line_offset(vec3 d, vec3 w, out float along)
//         for the line origin + t w (w unit) and a centre c, d = origin - c: the offset from c of
//         the line's nearest point to it, which lies `along` ahead of the origin (the balls'
//         tests: host/bvh/interior_ball.h, lib/layer_grid.glsl).
#ifndef FG_RAY_GLSL
#define FG_RAY_GLSL

// (A macro: GLSL allows no bit-cast in a const initializer.)
#define kRayInfinity uintBitsToFloat(0x7f800000u)
// 1 + 2 gamma(3) (Ize 2013): the far distance scaled by it never misses a box the exact ray
// touches.
const float kSlabFarScale = 1.0000003576;

vec3 safe_inverse(vec3 d) {
    // A zero component becomes a huge finite slope: no 0 * inf = NaN in the slab test.
    bvec3 tiny = lessThan(abs(d), vec3(1e-30));
    vec3 safe = mix(d, mix(vec3(1e-30), vec3(-1e-30), lessThan(d, vec3(0.0))), tiny);
    return vec3(1.0) / safe;
}

// Compare-and-select, not min/max: lavapipe gives GLSL min/max NaN semantics (three x86
// instructions each), `a < b ? a : b` is one. No NaN reaches here (safe_inverse keeps 0 * inf
// out), so the results are the same.
float fg_min(float a, float b) { return a < b ? a : b; }
float fg_max(float a, float b) { return a > b ? a : b; }
vec3 fg_min(vec3 a, vec3 b) { return mix(b, a, lessThan(a, b)); }
vec3 fg_max(vec3 a, vec3 b) { return mix(b, a, greaterThan(a, b)); }

float ray_box_entry(vec3 origin, vec3 inv_dir, float tmax, vec3 lo, vec3 hi) {
    vec3 t0 = (lo - origin) * inv_dir;
    vec3 t1 = (hi - origin) * inv_dir;
    vec3 tn = fg_min(t0, t1), tf = fg_max(t0, t1);
    float entry = fg_max(fg_max(tn.x, tn.y), fg_max(tn.z, 0.0));
    float exit_ = fg_min(fg_min(tf.x, tf.y), tf.z) * kSlabFarScale;
    return entry <= fg_min(exit_, tmax) ? entry : kRayInfinity;
}

vec3 line_offset(vec3 d, vec3 w, out float along) {
    along = -dot(d, w);
    return d + along * w;
}

vec3 offset_ray_origin(vec3 p, vec3 n) {
    const float kOrigin = 1.0 / 32.0;
    const float kFloatScale = 1.0 / 65536.0;
    const float kIntScale = 256.0;
    ivec3 ulps = ivec3(kIntScale * n);
    ivec3 bits = floatBitsToInt(p) + mix(ulps, -ulps, lessThan(p, vec3(0.0)));
    vec3 p_int = intBitsToFloat(bits);
    return mix(p_int, p + kFloatScale * n, lessThan(abs(p), vec3(kOrigin)));
}

#endif
