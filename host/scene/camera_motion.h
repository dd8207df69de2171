#pragma once
// Where a scene's camera is at a given frame: still, keyframed (eye and target linear between
// keys, held before the first and after the last), or orbiting an axis.
#include "scene/scene.h"

#include <glm/glm.hpp>

namespace fg::scene {

struct CameraPose {
    glm::vec3 eye, target, up;
};

CameraPose camera_at(const Camera& camera, double frame);

} // namespace fg::scene
