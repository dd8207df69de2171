#include "bvh/ray_triangle.h"

#include <utility>

namespace fg::bvh {

WatertightRay watertight_setup(const glm::vec3& origin, const glm::vec3& dir) {
    WatertightRay r;
    r.origin = origin;
    const glm::vec3 a = glm::abs(dir);
    r.kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    // Keep the winding of the sheared triangle the same as seen from the ray.
    if (dir[r.kz] < 0.0f) std::swap(r.kx, r.ky);
    r.sx = dir[r.kx] / dir[r.kz];
    r.sy = dir[r.ky] / dir[r.kz];
    r.sz = 1.0f / dir[r.kz];
    return r;
}

bool intersect_triangle(const WatertightRay& r, float tmax, const glm::vec3& v0, const glm::vec3& v1,
                        const glm::vec3& v2, float& t, glm::vec2& barycentric) {
    const glm::vec3 a = v0 - r.origin, b = v1 - r.origin, c = v2 - r.origin;
    const float ax = a[r.kx] - r.sx * a[r.kz], ay = a[r.ky] - r.sy * a[r.kz];
    const float bx = b[r.kx] - r.sx * b[r.kz], by = b[r.ky] - r.sy * b[r.kz];
    const float cx = c[r.kx] - r.sx * c[r.kz], cy = c[r.ky] - r.sy * c[r.kz];
    const float u = cx * by - cy * bx;
    const float v = ax * cy - ay * cx;
    const float w = bx * ay - by * ax;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
    const float det = u + v + w;
    if (det == 0.0f) return false;
    const float az = r.sz * a[r.kz], bz = r.sz * b[r.kz], cz = r.sz * c[r.kz];
    const float tt = u * az + v * bz + w * cz;
    // Accept on the divided t itself, not on tt against tmax * det: then whether a triangle is
    // taken depends on its own t only, and the nearest of several is found in any order.
    const float inv = 1.0f / det;
    const float th = tt * inv;
    if (!(th > 0.0f && th < tmax)) return false;
    t = th;
    barycentric = glm::vec2(v * inv, w * inv);
    return true;
}

} // namespace fg::bvh
