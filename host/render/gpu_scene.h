#pragma once
// The scene on the device, built once per scene and shared by every Renderer of it (the
// viewer's progressive levels and every settings change): the hair arrays, the skin BVH, its
// shading normals with the fur coverage, the environment map, the stand-ins for the BVHs a
// scene lacks, and the hair BVH (built the first time a ray-traced renderer asks for it). It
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

class GpuScene {
public:
    // Uses scene.hair, scene.skin and scene.environment (required); copies what it moves.
    GpuScene(vk::Context& ctx, const RenderScene& scene);
    ~GpuScene();
    GpuScene(const GpuScene&) = delete;
    GpuScene& operator=(const GpuScene&) = delete;

    // The hair and skin as uploaded: relative to origin().
    const HairArrays& hair() const { return *hair_; }
    const scene::Mesh* skin() const { return skin_; }
    glm::vec3 origin() const { return origin_; }
    bool has_skin() const { return has_skin_; }
    bool has_hair() const { return has_hair_; }
    const image::GpuEnvironment& environment() const { return *environment_; }
    // Builds and uploads the hair BVH unless it exists (ray-traced hair occlusion).
    void ensure_hair_bvh();
    // Bakes, calibrates and uploads the auto-density layer's tables unless they exist
    // (density "auto"; render/occlusion_density.h, render/layer_calibration.h). They depend on
    // the hair and skin only: density_scale is a uniform.
    void ensure_auto_layer();
    // Every binding of the scene's data into `table`: the hair BVH's when it exists and
    // `raytraced`, the auto layer's when it exists and `auto_layer`, the stand-ins otherwise.
    void bind(ResourceTable& table, bool raytraced, bool auto_layer) const;
    // The pipelines of this scene's renderers, shared between them.
    PipelineLibrary& pipelines() { return pipelines_; }

private:
    vk::Context& ctx_;
    glm::vec3 origin_{0.0f};
    const HairArrays* hair_ = nullptr;
    const scene::Mesh* skin_ = nullptr;
    // The moved copies (null when the centre is the origin).
    std::unique_ptr<HairArrays> local_hair_;
    std::unique_ptr<scene::Mesh> local_skin_;
    bool has_skin_ = false, has_hair_ = false;
    std::vector<BoundTexels> hair_texels_;
    std::unique_ptr<bvh::GpuBvh> skin_bvh_, hair_bvh_;
    std::unique_ptr<bvh::Bvh> skin_host_bvh_; // kept for the auto layer's calibration
    vk::TexelBuffer skin_normals_;
    vk::TexelBuffer strand_layer_, skin_layer_, layer_calibration_; // the auto layer's tables
    bool has_auto_layer_ = false;
    vk::TexelBuffer dummy_rgba_, dummy_rg_, dummy_rg32f_; // for the bindings a scene lacks
    std::unique_ptr<image::GpuEnvironment> environment_;
    PipelineLibrary pipelines_;
};

} // namespace fg::render
