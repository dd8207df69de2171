#pragma once
// The renderer: renders frames of a scene on the device (GpuScene) through the passes of
// render_layout.h (nine shaders, over a few command batches: docs/renderer.md), and reports
// what every pass cost.
#include "render/gpu_scene.h"
#include "render/passes.h"
#include "render/render_input.h"
#include "render_layout.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fg::vk {
class Context;
}

namespace fg::render {

struct FrameStats {
    std::vector<vk::PassTiming> passes; // GPU timestamps per pass
    double plan_ms = 0.0;               // host: cache planning and uploads
    double wall_ms = 0.0;               // host wall time of the whole frame
    gpu::RenderCounters counters{};
    uint32_t strands = 0, culled_strands = 0;
    uint32_t diffuse_entries = 0, specular_entries = 0; // allocated
    uint32_t requested_entries = 0;                     // gathered = requested
    uint32_t segments_in_pieces = 0;  // hair segments too large for one visibility invocation
    uint32_t visibility_pieces = 0;   // the pieces they were drawn in
    uint32_t submissions = 0;         // command buffers submitted and waited for
    uint64_t peak_device_bytes = 0;
    bool skin_pass = false, gather_pass = false, specular = false;
};

// What the renderer's construction cost (host wall time, ms): the time outside the frames.
// The scene's uploads count where this renderer built them (a shared GpuScene's earlier
// builds are not repeated): the skin only when the renderer made its own GpuScene.
struct SetupStats {
    double skin_ms = 0.0;       // skin BVH build and upload, fur coverage, shading normals
    double cull_masks_ms = 0.0; // the gather rays' skin culling masks (ray_cull.h)
    double hair_bvh_ms = 0.0;   // ray-traced occlusion only
    double auto_layer_ms = 0.0; // density "auto": the layer's tables and calibration
    double pipelines_ms = 0.0;  // the passes' pipelines (shader compiles on lavapipe), on a thread
                                // of their own beside the tables above (so not part of their sum)
    double total_ms = 0.0;      // the whole constructor
};

struct Frame {
    uint32_t width = 0, height = 0;
    std::vector<gpu::PixelOut> pixels; // row-major, row 0 at the top
    FrameStats stats;
};

// A Renderer holds what lives as long as one quality and one set of materials: the passes'
// pipelines (specialized to them) and the per-frame buffers, grown as frames need. The scene's
// device data is a GpuScene, shared: renderers for other settings of the same scene reuse it.
class Renderer {
public:
    // Uploads the scene (a GpuScene of its own), then as below.
    Renderer(vk::Context& ctx, const RenderScene& scene, const Quality& quality);
    // Renders `gpu_scene` with the materials and occlusion of `settings` (its hair, skin and
    // environment are gpu_scene's; settings' pointers are not read) at `quality`. Builds the
    // hair BVH into gpu_scene when the occlusion mode is ray-traced.
    Renderer(vk::Context& ctx, std::shared_ptr<GpuScene> gpu_scene, const RenderScene& settings,
             const Quality& quality);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Called with the fraction of the frame done (0 to 1) after each submission.
    using Progress = std::function<void(double)>;
    // `frame` numbers the frame of a sequence; only the random-rays variant looks at it.
    Frame render(const CameraDesc& camera, int frame = 1, const Progress& progress = {});

    // Reference mode: no cache, every hair sample gathers with these ray counts.
    bool reference() const { return !quality_.use_cache; }
    const SetupStats& setup_stats() const { return setup_; }

private:
    struct PerFrame;
    void ensure_frame_buffers(uint32_t samples, uint32_t pixels, uint32_t entries);
    gpu::FrameUniforms make_uniforms(const Camera& camera, uint32_t diffuse_entries,
                                     uint32_t entries) const;

    vk::Context& ctx_;
    std::shared_ptr<GpuScene> gpu_;
    HairMaterial material_;
    OcclusionSettings occlusion_;
    glm::vec3 skin_albedo_{0.0f};
    Quality quality_;
    SetupStats setup_;
    Specialization spec_;
    bool has_skin_ = false, has_hair_ = false, raytraced_ = false;
    bool near_field_ = false; // the hybrid: volumetric rays trace the hair near the point
    bool layer_grid_ = false; // the auto layer is the grid (render/occlusion_grid.h)
    std::unique_ptr<PerFrame> frame_;
    ResourceTable table_;
    std::unique_ptr<VisibilityPass> visibility_;
    std::unique_ptr<RequestPass> request_;
    std::unique_ptr<CompactPass> compact_;
    std::unique_ptr<GatherPass> gather_;
    std::unique_ptr<ReferencePass> reference_;
    std::unique_ptr<SkinListPass> skin_list_;
    std::unique_ptr<SkinShadePass> skin_shade_;
    std::unique_ptr<ResolvePass> resolve_;
};

} // namespace fg::render
