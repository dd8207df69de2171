#pragma once
// Rotation-minimizing frames along a strand polyline, in double (docs/model.md 1.1): double
// reflection (Wang, Juettler, Zheng, Liu 2008) carried from the root, the first x being the
// skin's surface tangent projected orthogonal to T. Never cross(T, up) with a fixed up.
// shaders/lib/frame.glsl is the same algorithm in float.
//
// Tangent of point i: the normalized sum of the unit directions of the nearest non-degenerate
// segments before and after it (the first / last such segment at the root / tip; the incoming
// one at an exact hairpin). A degenerate segment (a repeated point: length <= 2^-40 of the
// endpoints' magnitude) carries the frame unchanged. A strand with no non-degenerate segment
// gets a tangent orthogonal to x0.
//
// Rotation-minimizing, concretely: from point i to i+1 the frame turns by a rotation taking t_i
// to t_{i+1} whose angle is at most angle(t_i, c) + angle(c, t_{i+1}), c the chord direction, the
// polyline's total tangent turning between the two points (tests/model/frame_test.cpp checks it).
#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace fg::model {

// One frame per control point, carried from the root by double reflection. x0 is the skin's surface
// tangent at the root (any vector not parallel to the first tangent; it is projected).
struct Frame {
    glm::dvec3 t, x, y;
};
std::vector<Frame> rotation_minimizing_frames(std::span<const glm::dvec3> points, glm::dvec3 x0);

// The per-point tangents rotation_minimizing_frames uses (the same rules, same fallback).
std::vector<glm::dvec3> polyline_tangents(std::span<const glm::dvec3> points, glm::dvec3 x0);

// Local (canonical: z = t) coordinates -> world, and back.
inline glm::dvec3 to_world(const Frame& f, glm::dvec3 local) {
    return local.x * f.x + local.y * f.y + local.z * f.t;
}
inline glm::dvec3 to_local(const Frame& f, glm::dvec3 w) {
    return {glm::dot(w, f.x), glm::dot(w, f.y), glm::dot(w, f.t)};
}

// A unit vector orthogonal to unit n (Duff et al. 2017), the fallback where x0 is parallel to t.
glm::dvec3 orthonormal_basis_vector(glm::dvec3 n);

} // namespace fg::model
