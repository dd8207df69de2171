#pragma once
// The viewer's camera: the scene's pinhole camera moved by the mouse. Orbit turns the eye about
// the target (about the camera's up for horizontal motion, about its right axis for vertical),
// pan moves eye and target together in the image plane, zoom scales the eye's distance. Until
// the first move the camera is the scene's exactly, so an unmoved view renders what
// `furgather render` renders.
#include "render/camera.h"

namespace fg::viewer {

class OrbitCamera {
public:
    explicit OrbitCamera(const render::CameraDesc& home) : home_(home), desc_(home) {}

    // Mouse motion in window pixels.
    void orbit(double dx, double dy);
    void pan(double dx, double dy);
    // Scroll steps: positive moves closer (each step 10% of the distance).
    void zoom(double steps);
    void reset() { desc_ = home_; }

    // The current camera at width x height pixels.
    render::CameraDesc desc(uint32_t width, uint32_t height) const;

private:
    render::CameraDesc home_, desc_;
};

} // namespace fg::viewer
