// A shading point on a strand at normalized arc length s: position, rotation-minimizing frame
// (interpolated between control points and re-orthogonalized), occlusion normal and height.
// Needs render_common.glsl.
#ifndef FG_HAIR_POINT_GLSL
#define FG_HAIR_POINT_GLSL

struct HairPoint {
    vec3 p;     // on the centreline
    vec3 t;     // unit tangent, root to tip: the canonical frame's z
    vec3 x;     // canonical frame x (rotation-minimizing), y = cross(t, x)
    vec3 y;
    vec3 n_o;   // occlusion normal
    float h;    // normalized occlusion height
    float s;    // normalized arc length
    float layer; // fraction of the fur layer's density present here: 1 on a strand, the skin's
                 // fur coverage under it (render/fur_coverage.h)
    uint strand;
    uint seed;  // the strand's canonical sample seed
};

// Segment i of strand (first, count) whose arc-length range holds s: binary search, s values
// are non-decreasing along the strand (log2(count) texel fetches).
uint hair_segment_at(uint first, uint count, float s) {
    uint lo = first, hi = first + count - 1u; // invariant: s(lo) <= s < s(hi), or clamped
    while (hi - lo > 1u) {
        uint mid = (lo + hi) / 2u;
        if (texelFetch(hair_frames, int(mid)).w <= s) lo = mid; else hi = mid;
    }
    return lo;
}

HairPoint hair_point_at(uint strand, uint i, float t) {
    uvec4 info = texelFetch(strands, int(strand));
    vec4 pa = texelFetch(hair_points, int(i)), pb = texelFetch(hair_points, int(i + 1u));
    vec4 xa = texelFetch(hair_frames, int(i)), xb = texelFetch(hair_frames, int(i + 1u));
    vec4 ta = texelFetch(hair_tangents, int(i)), tb = texelFetch(hair_tangents, int(i + 1u));
    HairPoint hp;
    hp.p = mix(pa.xyz, pb.xyz, t);
    vec3 tangent = mix(ta.xyz, tb.xyz, t);
    // Neighbouring tangents are never opposite on a valid strand (prep drops such kinks'
    // degenerate segments); fall back to the segment direction if they nearly cancel.
    float tl = length(tangent);
    hp.t = tl > 1e-6 ? tangent / tl : normalize(pb.xyz - pa.xyz + vec3(0.0, 0.0, 1e-30));
    vec3 x = mix(xa.xyz, xb.xyz, t);
    x -= dot(x, hp.t) * hp.t;
    float xl = length(x);
    if (xl < 1e-6) { // cannot happen for frames carried along the strand; stay safe
        vec3 a = abs(hp.t.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
        x = a - dot(a, hp.t) * hp.t;
        xl = length(x);
    }
    hp.x = x / xl;
    hp.y = cross(hp.t, hp.x);
    hp.h = mix(ta.w, tb.w, t);
    hp.s = mix(xa.w, xb.w, t);
    hp.layer = 1.0;
    hp.n_o = texelFetch(strand_normals, int(strand)).xyz;
    hp.strand = strand;
    hp.seed = info.z;
    return hp;
}

HairPoint hair_point_at_s(uint strand, float s) {
    uvec4 info = texelFetch(strands, int(strand));
    uint i = hair_segment_at(info.x, info.y, s);
    float sa = texelFetch(hair_frames, int(i)).w, sb = texelFetch(hair_frames, int(i + 1u)).w;
    float t = sb > sa ? clamp((s - sa) / (sb - sa), 0.0, 1.0) : 0.0;
    return hair_point_at(strand, i, t);
}

#endif
