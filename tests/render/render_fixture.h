#pragma once
// Small scenes built in code for the renderer's tests: a groom (and optionally a skin) run
// through the product's own strand preparation, an environment, and the RenderScene over them.
#include "gpu.h"
#include "image/environment.h"
#include "render/renderer.h"
#include "render/scene_to_render.h"
#include "scene/groom.h"
#include "scene/mesh.h"
#include "scene/scene.h"

#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>

namespace fg::test {

struct TestScene {
    scene::Groom groom;
    std::optional<scene::Mesh> skin;
    image::Environment environment;
    render::HairArrays hair;
    render::RenderScene scene;
    render::Quality quality;
    float layer_thickness = 0.0f;
};

// Prepares `groom` on `skin` (N_O from the skin, or `occlusion.fixed_normal` when there is
// none) with the layer thickness `thickness`, lit by `env`; strands as given (fit_to_skin off).
std::unique_ptr<TestScene> make_test_scene(scene::Groom groom, std::optional<scene::Mesh> skin,
                                           image::Environment env, float thickness,
                                           glm::vec3 fixed_normal = {0.0f, 1.0f, 0.0f});

// A straight strand from `root` along `dir` with `points` control points and constant radius.
scene::Groom straight_strand(glm::vec3 root, glm::vec3 dir, float length, float radius,
                             uint32_t points = 16);
// A camera at `eye` looking at `target` (up +y) with a vertical fov in degrees.
render::CameraDesc look_at(glm::vec3 eye, glm::vec3 target, float fov_degrees, uint32_t width,
                           uint32_t height);
// Appends `b`'s strands to `a`.
void append_groom(scene::Groom& a, const scene::Groom& b);
// A bare skin plane (40 x 40 at the origin, facing +y, one cell) lit by `env`, with one short
// strand far off it, at 1 spp: frames of skin only. A camera at (0, 3, 4) looking at the origin
// sees plane everywhere.
std::unique_ptr<TestScene> bare_skin_plane(image::Environment env);

// A scene file's scene ready to render: its render setup and the camera of its first frame.
struct ReadyScene {
    std::unique_ptr<render::RenderSetup> setup;
    render::CameraDesc cam;
};
// The built-in furball (scene::default_scene) with `overrides` applied in order, as the
// command line's (key, value) settings (scene/overrides.h), ready to render.
ReadyScene default_scene_with(std::initializer_list<std::pair<std::string_view, std::string_view>> overrides);

// Mean of f(pixel) over pixels fully covered by hair (hair_coverage == 1) that `keep` accepts.
double mean_over_hair(const render::Frame& f, const std::function<double(const gpu::PixelOut&)>& v,
                      const std::function<bool(uint32_t x, uint32_t y)>& keep = {});
// Relative RMSE of `a` against `b` over pixels fully covered by hair in both, on beauty RGB:
// sqrt(sum (a - b)^2 / sum b^2).
double relative_rmse_on_hair(const render::Frame& a, const render::Frame& b);
// Expects every pixel of `a` and `b` to be the same to the bit.
void expect_same_pixels(const render::Frame& a, const render::Frame& b);

// An exact shortcut's check: `setup`'s scene rendered in the cache, reference (16 rays a lobe)
// and ray-traced modes, each twice, with the shortcut on and off (`set(scene, quality, on)`
// switches it); every pixel must be the same to the bit. `check(mode name, mode, on, off)` then
// checks the counters.
using ShortcutSwitch = std::function<void(render::RenderScene&, render::Quality&, bool on)>;
using ShortcutCheck = std::function<void(const char* mode_name, render::OcclusionMode mode,
                                         const gpu::RenderCounters& on, const gpu::RenderCounters& off)>;
void check_shortcut_is_exact(vk::Context& ctx, const render::RenderSetup& setup, const render::CameraDesc& cam,
                             const ShortcutSwitch& set, const ShortcutCheck& check);

} // namespace fg::test
