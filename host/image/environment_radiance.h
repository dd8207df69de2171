#pragma once
// The environment lookup in double precision: the reference that shaders/lib/environment.glsl
// is tested against, and the host's own lookup (stress-test bounds, previews). Conventions are
// in shaders/shared/environment_layout.h:
//   u = 0.5 + atan2(x, -z) / (2 pi), v = acos(y) / pi, for the unit direction in the map's
//   frame, which is the world direction turned by -rotation about +y.
#include "image/environment.h"

#include <glm/glm.hpp>

namespace fg::image {

// (u, v) of a direction (any length > 0) in the map's frame; u in [0, 1), u = 0.5 at the poles.
glm::dvec2 direction_to_uv(glm::dvec3 dir);
// The unit direction at (u, v): the inverse of direction_to_uv away from the poles.
glm::dvec3 uv_to_direction(glm::dvec2 uv);
// R_y(degrees) d: right-handed about +y (+x turns toward -z for positive angles).
glm::dvec3 rotate_y(glm::dvec3 d, double degrees);

// The sky at unit-direction height y: mix(horizon, y >= 0 ? zenith : ground, smoothstep(|y|)).
glm::dvec3 sky_radiance(const SkyColors& sky, double y);

// The map at (u, v), bilinear between texel centres, wrapping in u and clamping in v.
glm::dvec3 map_radiance(const Environment& env, glm::dvec2 uv);

// Radiance arriving from world direction `dir` (any length > 0), intensity applied.
glm::dvec3 environment_radiance(const Environment& env, glm::dvec3 dir);

} // namespace fg::image
