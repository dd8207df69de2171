// Rotation-minimizing frames along a strand polyline (docs/model.md 1.1): double reflection (Wang,
// Juettler, Zheng, Liu 2008), carried from the root, whose first x is the skin's surface tangent
// projected orthogonal to T. Never cross(T, up) with a fixed up. The host reference is
// host/model/frame_ref.h (rotation_minimizing_frames), which the renderer uses to build the
// per-point frames; these functions are the same steps in float for passes that need them.
//
// Per control point i the tangent is the bisector of the unit directions of the nearest
// non-degenerate segments before and after it (the first / last segment at the root / tip).
// A degenerate segment (repeated point) carries the frame unchanged. At an exact hairpin (the
// two directions cancel) the incoming direction is kept. A strand with no non-degenerate segment
// gets a tangent orthogonal to x0 from frame_orthonormal_basis.
//
// Usage: t_i = frame_vertex_tangent(...); f_0 = frame_root(t_0, x0);
//        f_{i+1} = frame_transport(f_i, P_i, P_{i+1}, t_{i+1}).
// A frame stored per point as (t, x), or interpolated between two points (lerp t and x), is
// rebuilt orthonormal by frame_root(normalize(t), x) (x is projected, y = t x x).
#ifndef FG_FRAME_GLSL
#define FG_FRAME_GLSL

struct HairFrame {
    vec3 t; // z of the canonical frame: the unit hair tangent, root to tip
    vec3 x;
    vec3 y; // t x x: (x, y, t) is right-handed
};

// Local (canonical) coordinates -> world, and back.
vec3 frame_to_world(HairFrame f, vec3 local) { return local.x * f.x + local.y * f.y + local.z * f.t; }
vec3 frame_to_local(HairFrame f, vec3 w) { return vec3(dot(w, f.x), dot(w, f.y), dot(w, f.t)); }

// A segment shorter than this times its endpoints' magnitude is degenerate (a repeated point):
// its float direction would be rounding noise.
const float kFrameDegenerate = 9.5367431640625e-7; // 2^-20

// Unit direction of p1 - p0, or false for a degenerate segment. Scaled by the largest
// component first, so lengths far below float's normal range still normalize.
bool frame_segment_direction(vec3 p0, vec3 p1, out vec3 dir) {
    vec3 d = p1 - p0;
    float m = max(max(abs(d.x), abs(d.y)), abs(d.z));
    vec3 a = max(abs(p0), abs(p1));
    float scale = max(max(a.x, a.y), a.z);
    dir = vec3(0.0, 0.0, 1.0);
    if (!(m > kFrameDegenerate * scale) || m == 0.0) return false;
    d /= m;
    dir = d * inversesqrt(dot(d, d));
    return true;
}

// A unit vector orthogonal to unit n, continuous except where n.z changes sign (Duff et al.
// 2017, "Building an orthonormal basis, revisited"). Only a fallback, never the frame itself.
vec3 frame_orthonormal_basis(vec3 n) {
    float sgn = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (sgn + n.z);
    float b = n.x * n.y * a;
    return vec3(1.0 + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
}

// Tangent at a control point from the unit directions of the segments before (d_in) and after
// (d_out) it; has_* false where there is none. `fallback` is used when neither exists.
vec3 frame_vertex_tangent(vec3 d_in, bool has_in, vec3 d_out, bool has_out, vec3 fallback) {
    if (has_in && has_out) {
        vec3 s = d_in + d_out;
        float l2 = dot(s, s);
        return l2 > 1e-12 ? s * inversesqrt(l2) : d_in;
    }
    if (has_in) return d_in;
    if (has_out) return d_out;
    return fallback;
}

// x0 projected orthogonal to t and normalized; a basis vector of t where x0 is (nearly)
// parallel to t or zero.
vec3 frame_project_x(vec3 t, vec3 x0) {
    vec3 x = x0 - dot(x0, t) * t;
    float l2 = dot(x, x);
    if (!(l2 > 1e-10 * dot(x0, x0)) || l2 == 0.0) return frame_orthonormal_basis(t);
    return x * inversesqrt(l2);
}

// The root frame: t0 (unit), x = x0 projected orthogonal to t0.
HairFrame frame_root(vec3 t0, vec3 x0) {
    HairFrame f;
    f.t = t0;
    f.x = frame_project_x(t0, x0);
    f.y = cross(t0, f.x);
    return f;
}

// One double-reflection step: from frame f at p0 to p1 with unit tangent t1 there.
// Reflection 1 in the plane bisecting the chord maps (t, x) to (tL, xL); reflection 2 in the
// plane bisecting t1 and tL maps tL onto t1; together a rotation taking t to t1. A degenerate
// chord (repeated point) reflects across the plane normal to t instead, the limit of a short
// chord along t: the step is then the minimal rotation from t to t1, and the identity when
// t1 == t, so a repeated point carries the frame. Where tL == t1 (both tangents orthogonal to the
// chord: a hairpin on both sides, where no choice is continuous) x is carried and projected.
// Re-orthonormalized (Gram-Schmidt) so float rounding cannot accumulate along the strand.
HairFrame frame_transport(HairFrame f, vec3 p0, vec3 p1, vec3 t1) {
    vec3 v1;
    if (!frame_segment_direction(p0, p1, v1)) v1 = f.t;
    vec3 x = f.x - 2.0 * dot(v1, f.x) * v1;
    vec3 t = f.t - 2.0 * dot(v1, f.t) * v1;
    vec3 v2 = t1 - t;
    float c2 = dot(v2, v2);
    if (c2 > 1e-12) x -= (2.0 / c2) * dot(v2, x) * v2;
    else x = f.x;
    HairFrame g;
    g.t = t1;
    g.x = frame_project_x(t1, x);
    g.y = cross(t1, g.x);
    return g;
}

#endif
