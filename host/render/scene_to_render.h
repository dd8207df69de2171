#pragma once
// From a loaded scene (scene/scene.h) to what the renderer consumes (render_input.h): hair
// prepared and laid out for the GPU, skins merged into one mesh, the environment loaded.
#include "image/environment.h"
#include "render/render_input.h"
#include "scene/mesh.h"
#include "scene/scene.h"
#include "prep/strand_prep.h"

#include <memory>

namespace fg::render {

struct RenderSetup {
    HairArrays hair;
    scene::Mesh skin; // every skin of the scene in one mesh
    image::Environment environment;
    RenderScene scene; // points into the members above
    Quality quality;
    scene::PrepStats prep;
    float layer_thickness = 0.0f;
};

// Needs scene::load_scene_assets() first. Returned by pointer: RenderScene points into it.
// `skin_bvhs`: scene::build_skin_bvhs(scene) when the caller has them (the children's), else
// the preparation builds its own.
std::unique_ptr<RenderSetup> make_render_setup(const scene::Scene& scene,
                                               const std::vector<bvh::Bvh>* skin_bvhs = nullptr);

// The materials, occlusion and quality of `scene` into `setup`, leaving the loaded hair, skin
// and environment alone: what the viewer re-runs when a key changes a setting.
void set_render_settings(const scene::Scene& scene, RenderSetup& setup);

// The GPU layout of prepared hair.
HairArrays hair_arrays(const scene::PreparedHair& prepared);

// The camera of `frame` (the scene's frame numbers; a still camera ignores it).
CameraDesc camera_for_frame(const scene::Scene& scene, int frame);

} // namespace fg::render
