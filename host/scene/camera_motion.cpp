#include "scene/camera_motion.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace fg::scene {

CameraPose camera_at(const Camera& camera, double frame) {
    CameraPose pose{camera.eye, camera.target, camera.up};
    if (camera.motion == CameraMotion::Keyframes && !camera.keys.empty()) {
        const auto& keys = camera.keys;
        if (frame <= keys.front().frame) return {keys.front().eye, keys.front().target, camera.up};
        if (frame >= keys.back().frame) return {keys.back().eye, keys.back().target, camera.up};
        const auto next = std::upper_bound(keys.begin(), keys.end(), frame,
                                           [](double f, const CameraKey& k) { return f < k.frame; });
        const CameraKey& b = *next;
        const CameraKey& a = *(next - 1);
        const float t = static_cast<float>((frame - a.frame) / (b.frame - a.frame));
        pose.eye = a.eye + t * (b.eye - a.eye);
        pose.target = a.target + t * (b.target - a.target);
    } else if (camera.motion == CameraMotion::Orbit) {
        const double degrees =
            static_cast<double>(camera.orbit.degrees_per_frame) * (frame - camera.first_frame);
        const glm::mat4 r =
            glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(degrees)), camera.orbit.axis);
        const glm::vec3 c = camera.orbit.center;
        pose.eye = c + glm::vec3(r * glm::vec4(camera.eye - c, 0.0f));
        pose.target = c + glm::vec3(r * glm::vec4(camera.target - c, 0.0f));
        pose.up = glm::vec3(r * glm::vec4(camera.up, 0.0f));
    }
    return pose;
}

} // namespace fg::scene
