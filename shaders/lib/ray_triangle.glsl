// Watertight ray/triangle intersection (Woop, Benthin, Wald 2013), two-sided. C++ twin:
// host/bvh/ray_triangle.h; `precise` keeps the compiler from fusing multiply-adds, so both
// compute the same floats and a shared edge's edge function is exactly negated on its two
// triangles (the property that makes the test watertight).
//
//   WatertightRay watertight_setup(vec3 origin, vec3 dir)
//   bool intersect_triangle(WatertightRay r, float tmax, vec3 v0, vec3 v1, vec3 v2,
//                           out float t, out vec2 barycentric)
//         hit at t in (0, tmax); barycentric = weights of v1 and v2.
#ifndef FG_RAY_TRIANGLE_GLSL
#define FG_RAY_TRIANGLE_GLSL

struct WatertightRay {
    vec3 origin;
    int kx, ky, kz; // kz: the dominant axis of dir
    vec3 shear;     // sx, sy, sz
};

WatertightRay watertight_setup(vec3 origin, vec3 dir) {
    WatertightRay r;
    r.origin = origin;
    vec3 a = abs(dir);
    r.kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
    r.kx = r.kz == 2 ? 0 : r.kz + 1;
    r.ky = r.kx == 2 ? 0 : r.kx + 1;
    if (dir[r.kz] < 0.0) {
        int k = r.kx;
        r.kx = r.ky;
        r.ky = k;
    }
    r.shear = vec3(dir[r.kx] / dir[r.kz], dir[r.ky] / dir[r.kz], 1.0 / dir[r.kz]);
    return r;
}

bool intersect_triangle(WatertightRay r, float tmax, vec3 v0, vec3 v1, vec3 v2, out float t,
                        out vec2 barycentric) {
    t = 0.0;
    barycentric = vec2(0.0);
    precise vec3 a = v0 - r.origin, b = v1 - r.origin, c = v2 - r.origin;
    precise float ax = a[r.kx] - r.shear.x * a[r.kz], ay = a[r.ky] - r.shear.y * a[r.kz];
    precise float bx = b[r.kx] - r.shear.x * b[r.kz], by = b[r.ky] - r.shear.y * b[r.kz];
    precise float cx = c[r.kx] - r.shear.x * c[r.kz], cy = c[r.ky] - r.shear.y * c[r.kz];
    precise float u = cx * by - cy * bx;
    precise float v = ax * cy - ay * cx;
    precise float w = bx * ay - by * ax;
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    precise float det = u + v + w;
    if (det == 0.0) return false;
    precise float tt = u * (r.shear.z * a[r.kz]) + v * (r.shear.z * b[r.kz]) + w * (r.shear.z * c[r.kz]);
    // Accepted on the divided t itself (as the C++ twin): the nearest hit is order-independent.
    precise float inv = 1.0 / det;
    precise float th = tt * inv;
    if (!(th > 0.0 && th < tmax)) return false;
    t = th;
    barycentric = vec2(v * inv, w * inv);
    return true;
}

#endif
