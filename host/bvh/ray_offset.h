#pragma once
// Robust ray origins with no scene-scale epsilon (Waechter and Binder, "A fast and robust method
// for avoiding self-intersection", Ray Tracing Gems ch. 6): the surface point is moved along the
// geometric normal by a fixed number of ulps of each coordinate (256 per unit of the normal's
// component), so the step grows with the coordinates' own rounding error at any scale and
// offset; within 1/32 of the origin, where ulps shrink to nothing, by a fixed 1/65536 instead.
// The GLSL twin is offset_ray_origin() in shaders/lib/ray.glsl.
#include <glm/glm.hpp>

namespace fg::bvh {

// `n`: the unit geometric normal on the side the ray leaves to (flip it for rays going in).
glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& n);

} // namespace fg::bvh
