// Ray/round-cone intersection, the hair primitive: the convex hull of the spheres (p0, r0) and
// (p1, r1) (host/bvh/segment_bvh.h says why round). C++ twin: host/bvh/ray_round_cone.h, which
// documents the method; the same floats in the same order.
//
//   bool intersect_round_cone(vec3 origin, vec3 dir, float tmax, vec4 p0r0, vec4 p1r1,
//                             out float t, out float s)
//         nearest hit at t in (0, tmax) (units of |dir|); s in [0, 1] along the segment.
//         Only entries count: an origin inside the round cone does not hit it.
#ifndef FG_RAY_ROUND_CONE_GLSL
#define FG_RAY_ROUND_CONE_GLSL

#include "lib/ray.glsl"

// Roots of a t^2 + 2 b t + c = 0, smaller first.
bool rc_solve_quadratic(float a, float b, float c, out float t0, out float t1) {
    t0 = 0.0;
    t1 = 0.0;
    precise float h = b * b - a * c;
    if (!(h >= 0.0) || a == 0.0) return false;
    precise float q = -(b + (b < 0.0 ? -sqrt(h) : sqrt(h)));
    t0 = q / a;
    t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) {
        float k = t0;
        t0 = t1;
        t1 = k;
    }
    return true;
}

// Sphere of radius r centred at -e from the origin; discriminant from the centre's distance to
// the ray line (no b^2 - c cancellation for small spheres).
bool rc_solve_sphere(vec3 e, vec3 dn, float r, out float t0, out float t1) {
    t0 = 0.0;
    t1 = 0.0;
    precise float b = dot(e, dn);
    precise vec3 perp = e - b * dn;
    precise float h = r * r - dot(perp, perp);
    if (!(h >= 0.0)) return false;
    precise float q = -(b + (b < 0.0 ? -sqrt(h) : sqrt(h)));
    precise float c = dot(e, e) - r * r;
    t0 = q;
    t1 = q != 0.0 ? c / q : q;
    if (t0 > t1) {
        float k = t0;
        t0 = t1;
        t1 = k;
    }
    return true;
}

// Whether `point` lies strictly inside the round cone: the union of the end spheres and the
// frustum of the tangent cone between their tangent circles.
bool round_cone_contains(vec3 point, vec4 p0r0, vec4 p1r1) {
    precise vec3 v = point - p0r0.xyz;
    precise vec3 ba = p1r1.xyz - p0r0.xyz;
    float r0 = p0r0.w, r1 = p1r1.w;
    if (dot(v, v) < r0 * r0) return true;
    precise vec3 w = v - ba;
    if (dot(w, w) < r1 * r1) return true;
    precise float len2 = dot(ba, ba);
    precise float len = sqrt(len2);
    precise float dr = r0 - r1;
    if (len <= abs(dr)) return false;
    precise vec3 axis = ba * (1.0 / len);
    precise float sin_a = dr / len;
    precise float cos2 = (len - dr) * (len + dr) / len2;
    precise float y = dot(v, axis);
    precise vec3 perp = v - y * axis;
    precise float p = r0 - sin_a * y;
    precise float s = (y - r0 * sin_a) / (len * cos2);
    return s >= 0.0 && s <= 1.0 && cos2 * dot(perp, perp) < p * p;
}

bool intersect_round_cone(vec3 origin, vec3 dir, float tmax, vec4 p0r0, vec4 p1r1, out float t_out,
                          out float s_out) {
    t_out = 0.0;
    s_out = 0.0;
    precise float dir_len = sqrt(dot(dir, dir));
    precise vec3 dn = dir * (1.0 / dir_len);
    vec3 p0 = p0r0.xyz, p1 = p1r1.xyz;
    float r0 = p0r0.w, r1 = p1r1.w;
    precise vec3 ba = p1 - p0;
    precise float len2 = dot(ba, ba);
    precise float len = sqrt(len2);
    precise float shift = dot(0.5 * (p0 + p1) - origin, dn);
    precise vec3 o = (origin - p0) + shift * dn;
    // Nearest candidate past the origin whatever tmax is; tmax decides at the end (C++ twin).
    float lo = -shift;

    float best = kRayInfinity;
    float best_s = 0.0;
    bool hit = false;
    float t0, t1;
    precise float dr = r0 - r1;
    if (len <= abs(dr)) {
        bool first = r0 >= r1;
        vec3 e = first ? o : o - ba;
        float r = first ? r0 : r1;
        float s = first ? 0.0 : 1.0;
        if (rc_solve_sphere(e, dn, r, t0, t1)) {
            if (t0 > lo && t0 < best) { best = t0; best_s = s; hit = true; }
            if (t1 > lo && t1 < best) { best = t1; best_s = s; hit = true; }
        }
    } else {
        precise vec3 axis = ba * (1.0 / len);
        precise float sin_a = dr / len;
        precise float cos2 = (len - dr) * (len + dr) / len2;
        precise float y0 = dot(o, axis), yd = dot(dn, axis);
        precise vec3 o_perp = o - y0 * axis, d_perp = dn - yd * axis;
        precise float p = r0 - sin_a * y0, q = sin_a * yd;
        precise float a = cos2 * dot(d_perp, d_perp) - q * q;
        precise float b = cos2 * dot(o_perp, d_perp) + p * q;
        precise float c = cos2 * dot(o_perp, o_perp) - p * p;
        precise float y_start = r0 * sin_a, y_span = len * cos2;
        if (rc_solve_quadratic(a, b, c, t0, t1)) {
            precise float s0 = (y0 + t0 * yd - y_start) / y_span;
            precise float s1 = (y0 + t1 * yd - y_start) / y_span;
            if (s0 >= 0.0 && s0 <= 1.0 && t0 > lo && t0 < best) { best = t0; best_s = s0; hit = true; }
            if (s1 >= 0.0 && s1 <= 1.0 && t1 > lo && t1 < best) { best = t1; best_s = s1; hit = true; }
        }
        if (rc_solve_sphere(o, dn, r0, t0, t1)) {
            precise float y_0 = y0 + t0 * yd - y_start, y_1 = y0 + t1 * yd - y_start;
            if (y_0 < 0.0 && t0 > lo && t0 < best) { best = t0; best_s = 0.0; hit = true; }
            if (y_1 < 0.0 && t1 > lo && t1 < best) { best = t1; best_s = 0.0; hit = true; }
        }
        if (rc_solve_sphere(o - ba, dn, r1, t0, t1)) {
            precise float y_0 = y0 + t0 * yd - y_start, y_1 = y0 + t1 * yd - y_start;
            if (y_0 > y_span && t0 > lo && t0 < best) { best = t0; best_s = 1.0; hit = true; }
            if (y_1 > y_span && t1 > lo && t1 < best) { best = t1; best_s = 1.0; hit = true; }
        }
    }
    if (!hit) return false;
    precise float t = (best + shift) / dir_len;
    if (!(t > 0.0 && t < tmax)) return false;
    // From inside, the nearest root is the exit: no hit (host twin says why).
    if (round_cone_contains(origin, p0r0, p1r1)) return false;
    t_out = t;
    s_out = best_s;
    return true;
}

#endif
