#pragma once
// What the renderer consumes, independent of how a scene was described: GPU-ready hair arrays,
// the skin, the environment, the materials and the quality settings. The CLI builds it from a
// scene file (scene_to_render.h); tests build it directly.
#include "render/cache_plan.h"
#include "render/camera.h"
#include "scene/scene.h"

#include <glm/glm.hpp>
#include <glm/trigonometric.hpp>

#include <cstdint>
#include <numbers>
#include <vector>

namespace fg::image {
struct Environment;
}

namespace fg::render {

enum class LobeModel { ConeShell, KajiyaKay };
enum class OcclusionMode { None, Volumetric, Raytraced };

// The defaults are the scene format's (scene/scene.h), converted as set_render_settings
// (scene_to_render.h) converts a scene's values, so a RenderScene built in code renders what
// `furgather render` renders for a scene that leaves them out: one set of defaults.
struct HairMaterial {
    glm::vec3 kd = scene::HairMaterial{}.kd;
    glm::vec3 ks = scene::HairMaterial{}.ks;
    float diffuse_th_min = glm::radians(scene::HairMaterial{}.diffuse_theta_min);
    float diffuse_th_max = glm::radians(scene::HairMaterial{}.diffuse_theta_max);
    float specular_half_width = glm::radians(scene::HairMaterial{}.specular_half_width);
    float specular_shift = glm::radians(scene::HairMaterial{}.specular_shift);
    bool diffuse_importance = scene::HairMaterial{}.diffuse_importance;
    bool specular_importance = scene::HairMaterial{}.specular_importance;
    LobeModel model = LobeModel::ConeShell;
    float kk_exponent = scene::HairMaterial{}.kajiya_kay_exponent;
};

struct OcclusionSettings {
    OcclusionMode mode = OcclusionMode::Volumetric;
    float density = scene::Occlusion{}.density; // optical depth of the whole layer at normal incidence
    bool skin = scene::Occlusion{}.skin;        // gather rays test the skin BVH
    // From the groom instead (render/occlusion_density.h), optical depth times density_scale.
    // Default false here, not the scene's auto: tests that build this struct stay hand-set.
    bool density_auto = false;
    float density_scale = scene::Occlusion{}.density_scale;
    bool layer_grid = scene::Occlusion{}.layer == scene::LayerKind::Grid; // else the column tables
    // The hybrid (volumetric only): gather rays trace the hair BVH over near_distance layer
    // thicknesses, the layer covers the path beyond (0: off). layer_thickness: scene units.
    float near_distance = scene::Occlusion{}.near_distance;
    float layer_thickness = 1;
};

struct Quality {
    uint32_t spp = scene::RenderSettings{}.spp; // a square number
    uint32_t diffuse_rays = scene::RenderSettings{}.diffuse_rays;
    uint32_t specular_rays = scene::RenderSettings{}.specular_rays;
    uint32_t skin_rays = 16; // per pixel, shared by its skin samples
    CacheSettings cache;
    bool use_cache = true; // false or reference: every hair sample gathers itself
    // Each shading point draws its own random rays, new every frame, instead of its strand's
    // canonical set: only for measuring what the canonical samples buy (frame coherence).
    bool random_rays_per_frame = false;
    // Rays per lobe in one gather dispatch (render_layout.h, kGatherRaysPerDispatch). Only
    // tests change it, to show that a gather past lavapipe's loop budget is refused.
    uint32_t gather_rays_per_dispatch = 64;
    // Pixel samples one hair-visibility invocation draws (kVisibilityPieceSamples); larger
    // segments go in pieces. Only tests change it, to compare splits and to show the unsplit
    // strand refused.
    uint32_t visibility_piece_samples = 16384;
    // Wall time each submission of the chunked passes (gathers, skin shading) aims at
    // (renderer.cpp, chunked): progress steps about this often, and the ~10 ms a dispatch costs
    // on lavapipe is about 1% of it per 64 rays of a lobe (a dispatch each). Only tests change
    // it, to show that the split leaves the image unchanged; not above 0: the smallest chunks.
    double submission_seconds = 1.0;
    // Gather rays whose skin test the culling masks prove a miss are not traced
    // (ray_cull_layout.h); the image is the same either way. Off by default: on lavapipe it
    // measured no gain while its masks took 1-3 s to build (docs/benchmarks.md); --cull-rays.
    bool cull_rays = scene::RenderSettings{}.cull_rays;
    bool operator==(const Quality&) const = default;
};

// Hair in the layout the passes read (render_layout.h, "Per point" and "Per strand").
struct HairArrays {
    std::vector<glm::vec4> points;      // P.xyz, radius
    std::vector<glm::vec4> frames;      // rotation-minimizing frame x.xyz, normalized arc length s
    std::vector<glm::vec4> tangents;    // unit tangent.xyz, h_O (normalized occlusion height)
    std::vector<uint32_t> point_strand; // strand of each point
    std::vector<glm::uvec4> strands;    // first point, point count, seed, 0
    std::vector<glm::vec4> strand_normals; // N_O.xyz, strand length
    std::vector<uint32_t> strand_offsets;  // strand i: points[o[i] .. o[i+1])
    std::size_t strand_count() const { return strands.size(); }
};

struct RenderScene {
    const HairArrays* hair = nullptr;       // may be empty (no strands)
    const scene::Mesh* skin = nullptr;      // null or empty: no skin (its passes are skipped)
    const image::Environment* environment = nullptr; // required
    // The triangle count of each scene skin merged into `skin`, in order: each closed one gets a
    // ball inside it (bvh/interior_ball.h), and gather rays that enter a ball are blocked without
    // a skin traversal (the same image). Empty: no balls. At most kMaxSkinBalls are used.
    std::vector<uint32_t> skin_parts;
    // Gather rays from outside the skin's bounding ball (bvh/bounding_ball.h) whose lines miss it
    // skip the skin traversal (the same image); off only to compare with and without.
    bool bound_skin = true;
    glm::vec3 skin_albedo = scene::SkinMaterial{}.albedo;
    HairMaterial hair_material;
    OcclusionSettings occlusion;
};

} // namespace fg::render
