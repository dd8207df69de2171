#pragma once
// The scene on the device, built once per scene and shared by every Renderer of it (the
// viewer's progressive levels and every settings change): the hair arrays, the skin BVH, its
// shading normals with the fur coverage, the environment map, the stand-ins for the BVHs a
// scene lacks, the hair BVH (built the first time a ray-traced renderer asks for it) and the
// gather rays' skin culling masks (the first time a renderer with Quality::cull_rays asks). It
// owns every upload; nothing in it depends on the materials, the occlusion settings or the
// quality; the pipelines it keeps are keyed by their specialization. Positions are relative to
// origin(), the centre of the scene's bounds.
#include "render/pipeline_library.h"
#include "render/render_input.h"
#include "render/resource_table.h"
#include "render/scene_upload.h"
#include "scene/mesh.h"
#include "vk/buffer.h"

#include <glm/glm.hpp>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace fg::bvh {
struct Bvh;
struct GpuBvh;
}
namespace fg::image {
class GpuEnvironment;
}
namespace fg::vk {
class Context;
}

namespace fg::render {
struct OcclusionDensity;
struct OcclusionGrid;

// Host wall times of the scene's uploads so far (ms); each ensure_* adds its build once.
struct GpuSceneTimes {
    double construct_ms = 0.0;  // the whole constructor
    double skin_ms = 0.0;       // skin BVH build and upload, fur coverage, shading normals
    double hair_bvh_ms = 0.0;   // ensure_hair_bvh
    double auto_layer_ms = 0.0; // ensure_auto_layer
    double ray_cull_ms = 0.0;   // ensure_ray_cull
};

// The centre of the scene's finite bounds (hair points and skin vertices; zero when there are
// none): the GpuScene renders relative to it.
glm::vec3 render_origin(const HairArrays& hair, const scene::Mesh* skin);
// Subtracts `origin` from every hair point and skin vertex (skin may be null): the move above.
void shift_by(HairArrays& hair, scene::Mesh* skin, const glm::vec3& origin);

class GpuScene {
public:
    // Uses scene.hair, scene.skin and scene.environment (required); copies what it moves.
    GpuScene(vk::Context& ctx, const RenderScene& scene);
    ~GpuScene();
    GpuScene(const GpuScene&) = delete;
    GpuScene& operator=(const GpuScene&) = delete;

    // The hair as uploaded: relative to origin().
    const HairArrays& hair() const { return *hair_; }
    glm::vec3 origin() const { return origin_; }
    bool has_skin() const { return has_skin_; }
    bool has_hair() const { return has_hair_; }
    // Balls inside the closed skins (RenderScene::skin_parts) relative to origin(), the largest
    // kMaxSkinBalls first.
    const std::vector<glm::vec4>& skin_balls() const { return skin_balls_; }
    // The ball around the skin (bvh/bounding_ball.h) relative to origin(); none without a skin
    // or with RenderScene::bound_skin off.
    const std::optional<glm::vec4>& skin_bound() const { return skin_bound_; }
    // The strands in the order the cache lays out their tiles (render/strand_order.h).
    const std::vector<uint32_t>& tile_order() const { return tile_order_; }
    const image::GpuEnvironment& environment() const { return *environment_; }
    // Builds and uploads the hair BVH unless it exists (ray-traced hair occlusion).
    void ensure_hair_bvh();
    // Bakes, calibrates and uploads the auto-density layer's tables unless they exist
    // (density "auto"; render/occlusion_density.h, render/layer_calibration.h). They depend on
    // the hair and skin only (density_scale is a uniform), the calibration also on the hybrid's
    // near range (near_height layer thicknesses, near_distance scene units; 0: off): a new one
    // recalibrates. grid: the layer as a grid in space (render/occlusion_grid.h, its voxel from
    // layer_thickness, scene units) instead of the column tables; each kind is built once.
    void ensure_auto_layer(float near_height, float near_distance, bool grid, float layer_thickness);
    // The grid layer once ensure_auto_layer built it (else null).
    const OcclusionGrid* layer_grid() const { return layer_grid_.get(); }
    // Whether culling masks can exist: gather rays from hair points tested against a skin.
    bool can_cull_rays() const { return has_skin_ && has_hair_; }
    // Builds and uploads the gather rays' skin culling masks (render/ray_cull.h) unless they
    // exist; none unless can_cull_rays().
    void ensure_ray_cull();
    // Every binding of the scene's data into `table`: the hair BVH's when it exists and
    // `raytraced`, the auto layer's when it exists and `auto_layer`, the culling masks when
    // they exist and `ray_cull`, the stand-ins otherwise.
    // near_height, grid: which calibration and kind of the auto layer (ensure_auto_layer's).
    void bind(ResourceTable& table, bool raytraced, bool auto_layer, bool ray_cull,
              float near_height = 0.0f, bool grid = false) const;
    const GpuSceneTimes& times() const { return times_; }
    // The pipelines of this scene's renderers, shared between them.
    PipelineLibrary& pipelines() { return pipelines_; }

private:
    // The hair as a groom and its host BVH, built once on first use: the ray-traced mode and the
    // hybrid upload it (and then the auto layer's calibration traces it too).
    const bvh::Bvh& host_hair_bvh();
    const scene::Groom& hair_groom(); // built on first use
    // The tree the auto layer's calibration traces: host_hair_bvh() where it was built already
    // (the device traces it), else a faster build with the same hits (kCalibrationSegmentsPerBox).
    const bvh::Bvh& calibration_hair_bvh();

    vk::Context& ctx_;
    glm::vec3 origin_{0.0f};
    const HairArrays* hair_ = nullptr;
    const scene::Mesh* skin_ = nullptr;
    // The moved copies (null when the centre is the origin).
    std::unique_ptr<HairArrays> local_hair_;
    std::unique_ptr<scene::Mesh> local_skin_;
    bool has_skin_ = false, has_hair_ = false;
    std::vector<glm::vec4> skin_balls_;
    std::optional<glm::vec4> skin_bound_;
    std::vector<uint32_t> tile_order_;
    std::vector<BoundTexels> hair_texels_;
    std::unique_ptr<bvh::GpuBvh> skin_bvh_, hair_bvh_;
    std::unique_ptr<bvh::Bvh> skin_host_bvh_; // kept for the auto layer's calibration
    std::unique_ptr<scene::Groom> hair_groom_;
    std::unique_ptr<bvh::Bvh> hair_host_bvh_;
    std::unique_ptr<bvh::Bvh> hair_calibration_bvh_; // none where hair_host_bvh_ came first
    vk::TexelBuffer skin_normals_;
    vk::TexelBuffer strand_layer_, skin_layer_;       // the auto layer's tables
    std::unique_ptr<OcclusionDensity> layer_density_; // kept for further calibrations
    std::unique_ptr<OcclusionGrid> layer_grid_;       // the same for the grid layer
    vk::TexelBuffer layer_bricks_, layer_voxels_;
    // The calibration per layer kind (grid or not) and hybrid near height (0: the layer alone),
    // each kept while the scene lives: a renderer's bindings may point at any of them.
    std::map<std::pair<bool, float>, vk::TexelBuffer> layer_calibrations_;
    vk::TexelBuffer ray_cull_; // the gather rays' skin culling masks (ray_cull.h)
    vk::TexelBuffer dummy_rgba_, dummy_rg_, dummy_rg32f_, dummy_rgba32ui_, dummy_r32ui_; // for the bindings a scene lacks
    GpuSceneTimes times_;
    std::unique_ptr<image::GpuEnvironment> environment_;
    PipelineLibrary pipelines_;
};

} // namespace fg::render
