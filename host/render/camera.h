#pragma once
// The pinhole camera of a frame: the same projection on the host (cache planning, culling) and
// in the passes (camera_ray and project in shaders/passes/render_common.glsl); FrameUniforms
// carries it to the GPU.
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>

namespace fg::render {

struct CameraDesc {
    glm::vec3 eye{0.0f, 0.0f, 4.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_degrees = 40.0f;
    uint32_t width = 640;
    uint32_t height = 480;
};

struct Camera {
    glm::vec3 eye, forward, right, up;
    float tan_half_fov = 0.0f;
    float aspect = 1.0f;
    uint32_t width = 0, height = 0;

    // Throws fg::InputError when the look-at is degenerate (eye == target, up along the view).
    static Camera from(const CameraDesc& d);

    // Pixel coordinates (x right, y down, [0, width) x [0, height)) and view depth of a point;
    // nothing for points at or behind `near_depth`.
    struct Projected {
        glm::vec2 pixel;
        float depth;
    };
    std::optional<Projected> project(glm::vec3 p, float near_depth) const;
    // Pixels per world unit at view depth `depth` (vertical and horizontal are equal).
    float pixels_per_unit(float depth) const { return 0.5f * float(height) / (tan_half_fov * depth); }
    // Unit direction of the ray through pixel coordinates `pixel`.
    glm::vec3 ray_direction(glm::vec2 pixel) const;
};

} // namespace fg::render
