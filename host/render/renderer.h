#pragma once
// The renderer: uploads a RenderScene once, then renders frames through the six passes of
// render_layout.h in one command batch each, and reports what every pass cost.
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
    uint64_t peak_device_bytes = 0;
    bool skin_pass = false, gather_pass = false, specular = false;
};

// What the renderer's construction cost (host wall time, ms): the time outside the frames.
struct SetupStats {
    double skin_ms = 0.0;       // skin BVH build and upload, fur coverage, shading normals
    double cull_masks_ms = 0.0; // the gather rays' skin culling masks (ray_cull.h)
    double hair_bvh_ms = 0.0;   // ray-traced occlusion only
    double pipelines_ms = 0.0;  // the passes' pipelines (shader compiles on lavapipe)
    double total_ms = 0.0;      // the whole constructor
};

struct Frame {
    uint32_t width = 0, height = 0;
    std::vector<gpu::PixelOut> pixels; // row-major, row 0 at the top
    FrameStats stats;
};

class Renderer {
public:
    // Uploads hair, skin BVH, environment; builds the pipelines for this scene and quality.
    Renderer(vk::Context& ctx, const RenderScene& scene, const Quality& quality);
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
    struct Static;
    struct PerFrame;
    void ensure_frame_buffers(uint32_t samples, uint32_t pixels, uint32_t entries);
    gpu::FrameUniforms make_uniforms(const Camera& camera, uint32_t diffuse_entries,
                                     uint32_t entries) const;
    void relocate_to_scene_origin();

    vk::Context& ctx_;
    RenderScene scene_;
    // The centre of the scene's bounds; the GPU sees every position and the camera relative to
    // it. local_hair_ / local_skin_ hold the moved copies (null when the centre is the origin).
    glm::vec3 origin_{0.0f};
    std::unique_ptr<HairArrays> local_hair_;
    std::unique_ptr<scene::Mesh> local_skin_;
    Quality quality_;
    SetupStats setup_;
    Specialization spec_;
    bool has_skin_ = false, has_hair_ = false, raytraced_ = false;
    std::unique_ptr<Static> static_;
    std::unique_ptr<PerFrame> frame_;
    ResourceTable table_;
    std::unique_ptr<VisibilityPass> visibility_;
    std::unique_ptr<RequestPass> request_;
    std::unique_ptr<CompactPass> compact_;
    std::unique_ptr<GatherPass> gather_;
    std::unique_ptr<ReferencePass> reference_;
    std::unique_ptr<SkinShadePass> skin_shade_;
    std::unique_ptr<ResolvePass> resolve_;
};

} // namespace fg::render
