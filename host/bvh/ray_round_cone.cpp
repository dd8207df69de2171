#include "bvh/ray_round_cone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fg::bvh {
namespace {

// The roots of a t^2 + 2 b t + c = 0 in the order (smaller, larger); false when there are none.
// The cancellation-free form: q = -(b + sign(b) sqrt(b^2 - a c)), roots q / a and c / q.
template <class T> bool solve_quadratic(T a, T b, T c, T& t0, T& t1) {
    const T h = b * b - a * c;
    if (!(h >= T(0)) || a == T(0)) return false;
    const T q = -(b + (b < T(0) ? -std::sqrt(h) : std::sqrt(h)));
    t0 = q / a;
    t1 = q != T(0) ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

// Sphere of radius r whose centre is at -e from the origin, unit direction dn. The discriminant
// comes from the distance of the centre to the ray line, not from b^2 - c, which would cancel
// for spheres much smaller than their distance (Haines et al., Ray Tracing Gems ch. 7).
template <class T>
bool solve_sphere(const glm::vec<3, T>& e, const glm::vec<3, T>& dn, T r, T& t0, T& t1) {
    const T b = glm::dot(e, dn);
    const glm::vec<3, T> perp = e - b * dn;
    const T h = r * r - glm::dot(perp, perp);
    if (!(h >= T(0))) return false;
    const T q = -(b + (b < T(0) ? -std::sqrt(h) : std::sqrt(h)));
    const T c = glm::dot(e, e) - r * r;
    t0 = q;
    t1 = q != T(0) ? c / q : q;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

} // namespace

template <class T>
bool round_cone_contains(const glm::vec<3, T>& point, const glm::vec<4, T>& p0r0, const glm::vec<4, T>& p1r1) {
    using V = glm::vec<3, T>;
    const V v = point - V(p0r0), ba = V(p1r1) - V(p0r0);
    const T r0 = p0r0.w, r1 = p1r1.w;
    // The union of the end spheres and the frustum of the tangent cone between their tangent
    // circles (the intersector's three parts).
    if (glm::dot(v, v) < r0 * r0) return true;
    const V w = v - ba;
    if (glm::dot(w, w) < r1 * r1) return true;
    const T len2 = glm::dot(ba, ba);
    const T len = std::sqrt(len2);
    const T dr = r0 - r1;
    if (len <= std::abs(dr)) return false; // one sphere holds the other: tested above
    const V axis = ba * (T(1.0) / len);
    const T sin_a = dr / len;
    const T cos2 = (len - dr) * (len + dr) / len2;
    const T y = glm::dot(v, axis);
    const V perp = v - y * axis;
    const T p = r0 - sin_a * y;
    const T s = (y - r0 * sin_a) / (len * cos2);
    return s >= T(0.0) && s <= T(1.0) && cos2 * glm::dot(perp, perp) < p * p;
}

template <class T>
bool intersect_round_cone(const glm::vec<3, T>& origin, const glm::vec<3, T>& dir, T tmax,
                          const glm::vec<4, T>& p0r0, const glm::vec<4, T>& p1r1, T& t_out, T& s_out) {
    using V = glm::vec<3, T>;
    const T dir_len = std::sqrt(glm::dot(dir, dir));
    const V dn = dir * (T(1.0) / dir_len);
    const V p0(p0r0), p1(p1r1);
    const T r0 = p0r0.w, r1 = p1r1.w;
    const V ba = p1 - p0;
    const T len2 = glm::dot(ba, ba);
    const T len = std::sqrt(len2);
    // Distances below are along the unit direction from a shifted origin o (relative to p0).
    const T shift = glm::dot(T(0.5) * (p0 + p1) - origin, dn);
    const V o = (origin - p0) + shift * dn;
    // The nearest candidate past the origin (t > 0 is t_local > -shift), whatever tmax is: the
    // segment's t then depends on the segment alone and tmax only decides at the end, so the
    // nearest of several segments is found in any order.
    const T lo = -shift;

    T best = std::numeric_limits<T>::infinity();
    T best_s = T(0.0);
    bool hit = false;
    const auto take = [&](T t, T s) {
        if (t > lo && t < best) {
            best = t;
            best_s = s;
            hit = true;
        }
    };
    const T dr = r0 - r1;
    if (len <= std::abs(dr)) {
        // One sphere holds the other (or p0 == p1): the round cone is the bigger sphere.
        const bool first = r0 >= r1;
        const V e = first ? o : o - ba;
        const T r = first ? r0 : r1;
        T t0, t1;
        if (solve_sphere(e, dn, r, t0, t1)) {
            take(t0, first ? T(0.0) : T(1.0));
            take(t1, first ? T(0.0) : T(1.0));
        }
    } else {
        const V axis = ba * (T(1.0) / len);
        const T sin_a = dr / len;
        const T cos2 = (len - dr) * (len + dr) / len2; // cos^2 of the half-angle
        const T y0 = glm::dot(o, axis), yd = glm::dot(dn, axis);
        const V o_perp = o - y0 * axis, d_perp = dn - yd * axis;
        // Lateral: (rho^2) cos^2 = (r0 - y sin)^2 with rho the distance to the axis, y along it.
        const T p = r0 - sin_a * y0, q = sin_a * yd;
        const T a = cos2 * glm::dot(d_perp, d_perp) - q * q;
        const T b = cos2 * glm::dot(o_perp, d_perp) + p * q;
        const T c = cos2 * glm::dot(o_perp, o_perp) - p * p;
        // The lateral surface owns the points whose generating sphere centre lies on the
        // segment: y - r0 sin in [0, len cos^2], i.e. s = (y - r0 sin) / (len cos^2) in [0, 1].
        const T y_start = r0 * sin_a, y_span = len * cos2;
        T t0, t1;
        if (solve_quadratic(a, b, c, t0, t1)) {
            for (T t : {t0, t1}) {
                const T s = (y0 + t * yd - y_start) / y_span;
                if (s >= T(0.0) && s <= T(1.0)) take(t, s);
            }
        }
        // Caps: sphere 0 owns s < 0, sphere 1 owns s > 1.
        if (solve_sphere(o, dn, r0, t0, t1)) {
            for (T t : {t0, t1})
                if (y0 + t * yd - y_start < T(0.0)) take(t, T(0.0));
        }
        const V e = o - ba;
        if (solve_sphere(e, dn, r1, t0, t1)) {
            for (T t : {t0, t1})
                if (y0 + t * yd - y_start > y_span) take(t, T(1.0));
        }
    }
    if (!hit) return false;
    const T t = (best + shift) / dir_len;
    if (!(t > T(0.0) && t < tmax)) return false;
    // The nearest root past an origin inside the cone is its exit: no hit (only then tested,
    // so rays that miss pay nothing for it).
    if (round_cone_contains(origin, p0r0, p1r1)) return false;
    t_out = t;
    s_out = best_s;
    return true;
}

template bool round_cone_contains<float>(const glm::vec3&, const glm::vec4&, const glm::vec4&);
template bool round_cone_contains<double>(const glm::dvec3&, const glm::dvec4&, const glm::dvec4&);
template bool intersect_round_cone<float>(const glm::vec3&, const glm::vec3&, float, const glm::vec4&,
                                          const glm::vec4&, float&, float&);
template bool intersect_round_cone<double>(const glm::dvec3&, const glm::dvec3&, double, const glm::dvec4&,
                                           const glm::dvec4&, double&, double&);

} // namespace fg::bvh
