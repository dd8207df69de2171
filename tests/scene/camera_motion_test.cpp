// Camera motion over a frame range: keyframes interpolate linearly and hold at the ends; an
// orbit turns eye and target about its axis.
#include "scene/camera_motion.h"

#include <gtest/gtest.h>

namespace fg::test {
namespace {

using namespace fg::scene;

TEST(CameraMotion, StillCameraNeverMoves) {
    Camera c;
    c.eye = {1, 2, 3};
    EXPECT_EQ(camera_at(c, 17).eye, glm::vec3(1, 2, 3));
}

TEST(CameraMotion, KeyframesInterpolateLinearlyAndHold) {
    Camera c;
    c.motion = CameraMotion::Keyframes;
    c.keys = {{1, {0, 0, 10}, {0, 0, 0}}, {3, {4, 0, 10}, {2, 0, 0}}, {7, {4, 8, 10}, {2, 0, 0}}};
    EXPECT_EQ(camera_at(c, 0).eye, glm::vec3(0, 0, 10));
    EXPECT_EQ(camera_at(c, 2).eye, glm::vec3(2, 0, 10));
    EXPECT_EQ(camera_at(c, 2).target, glm::vec3(1, 0, 0));
    EXPECT_EQ(camera_at(c, 3).eye, glm::vec3(4, 0, 10));
    EXPECT_EQ(camera_at(c, 4).eye, glm::vec3(4, 2, 10));
    EXPECT_EQ(camera_at(c, 100).eye, glm::vec3(4, 8, 10));
}

TEST(CameraMotion, OrbitTurnsAboutTheAxisFromTheFirstFrame) {
    Camera c;
    c.eye = {0, 1, 5};
    c.target = {0, 1, 0};
    c.first_frame = 10;
    c.motion = CameraMotion::Orbit;
    c.orbit = {{0, 0, 0}, {0, 1, 0}, 90};
    const CameraPose at_start = camera_at(c, 10);
    EXPECT_NEAR(at_start.eye.z, 5.0f, 1e-6f);
    const CameraPose quarter = camera_at(c, 11); // +90 degrees about +y: +z goes to +x
    EXPECT_NEAR(quarter.eye.x, 5.0f, 1e-5f);
    EXPECT_NEAR(quarter.eye.y, 1.0f, 1e-5f);
    EXPECT_NEAR(quarter.eye.z, 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(quarter.target - glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
}

} // namespace
} // namespace fg::test
