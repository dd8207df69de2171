#include "render/camera.h"

#include "core/error.h"

#include <cmath>

namespace fg::render {

Camera Camera::from(const CameraDesc& d) {
    if (!(d.fov_y_degrees > 0.0f && d.fov_y_degrees < 180.0f))
        throw InputError("camera: fov must be in (0, 180) degrees");
    if (d.width == 0 || d.height == 0) throw InputError("camera: resolution must be positive");
    Camera c;
    c.eye = d.eye;
    const glm::vec3 view = d.target - d.eye;
    if (!(glm::length(view) > 0.0f) || !std::isfinite(glm::length(view)))
        throw InputError("camera: eye and target must differ and be finite");
    c.forward = glm::normalize(view);
    const glm::vec3 side = glm::cross(c.forward, d.up);
    if (!(glm::length(side) > 1e-6f * glm::length(d.up)))
        throw InputError("camera: up must not be parallel to the view direction");
    c.right = glm::normalize(side);
    c.up = glm::cross(c.right, c.forward);
    c.tan_half_fov = std::tan(glm::radians(d.fov_y_degrees) * 0.5f);
    c.width = d.width;
    c.height = d.height;
    c.aspect = float(d.width) / float(d.height);
    return c;
}

std::optional<Camera::Projected> Camera::project(glm::vec3 p, float near_depth) const {
    const glm::vec3 v = p - eye;
    const float z = glm::dot(v, forward);
    if (!(z > near_depth)) return std::nullopt;
    const float x = glm::dot(v, right) / (z * tan_half_fov * aspect);
    const float y = glm::dot(v, up) / (z * tan_half_fov);
    return Projected{{(x + 1.0f) * 0.5f * float(width), (1.0f - y) * 0.5f * float(height)}, z};
}

glm::vec3 Camera::ray_direction(glm::vec2 pixel) const {
    const float x = (2.0f * pixel.x / float(width) - 1.0f) * tan_half_fov * aspect;
    const float y = (1.0f - 2.0f * pixel.y / float(height)) * tan_half_fov;
    return glm::normalize(forward + x * right + y * up);
}

} // namespace fg::render
