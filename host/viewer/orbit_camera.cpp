#include "viewer/orbit_camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace fg::viewer {
namespace {

constexpr float kRadiansPerPixel = 0.01f;
// Vertical orbit stops this close (radians) to the up axis: a view along up is degenerate.
constexpr float kPoleMargin = 0.02f;

} // namespace

void OrbitCamera::orbit(double dx, double dy) {
    const glm::vec3 up = glm::normalize(desc_.up);
    glm::vec3 offset = desc_.eye - desc_.target;
    const float yaw = -float(dx) * kRadiansPerPixel;
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), yaw, up) * glm::vec4(offset, 0.0f));
    // Pitch: limited so the view direction never crosses the up axis.
    const float len = glm::length(offset);
    const float polar = std::acos(std::clamp(glm::dot(offset / len, up), -1.0f, 1.0f));
    const float target_polar =
        std::clamp(polar - float(dy) * kRadiansPerPixel, kPoleMargin, 3.14159265f - kPoleMargin);
    const glm::vec3 right = glm::normalize(glm::cross(up, offset));
    offset = glm::vec3(glm::rotate(glm::mat4(1.0f), target_polar - polar, right) *
                       glm::vec4(offset, 0.0f));
    desc_.eye = desc_.target + offset;
}

void OrbitCamera::pan(double dx, double dy) {
    const glm::vec3 forward = glm::normalize(desc_.target - desc_.eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, desc_.up));
    const glm::vec3 cam_up = glm::cross(right, forward);
    // World units per pixel at the target's depth, for the home camera's height.
    const float dist = glm::length(desc_.target - desc_.eye);
    const float per_px = 2.0f * dist * std::tan(glm::radians(desc_.fov_y_degrees) * 0.5f) /
                         float(std::max(desc_.height, 1u));
    const glm::vec3 move = (-float(dx) * right + float(dy) * cam_up) * per_px;
    desc_.eye += move;
    desc_.target += move;
}

void OrbitCamera::zoom(double steps) {
    const float scale = std::pow(0.9f, float(steps));
    desc_.eye = desc_.target + (desc_.eye - desc_.target) * scale;
}

render::CameraDesc OrbitCamera::desc(uint32_t width, uint32_t height) const {
    render::CameraDesc d = desc_;
    d.width = width;
    d.height = height;
    return d;
}

} // namespace fg::viewer
