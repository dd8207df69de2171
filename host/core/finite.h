#pragma once
// A point whose coordinates are all finite (no NaN, no infinity): what every reader and bake
// tests before it uses a point.
#include <glm/glm.hpp>

#include <cmath>

namespace fg {

inline bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

} // namespace fg
