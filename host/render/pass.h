#pragma once
// A render pass on the host: its compute pipeline (specialized for the scene, from the scene's
// PipelineLibrary) and its descriptor set, rebound from the ResourceTable whenever the frame's
// buffers change.
#include "bindings.h"
#include "render/pipeline_library.h"
#include "render/resource_table.h"
#include "render_layout.h"
#include "vk/pipeline.h"

#include <memory>
#include <string>
#include <vector>

namespace fg::vk {
class Context;
class CommandBatch;
} // namespace fg::vk

namespace fg::render {

class Pass {
public:
    // The pipeline comes from `pipelines` (shared with other renderers of the scene); the
    // descriptor set is this pass's own.
    Pass(PipelineLibrary& pipelines, const std::string& name, const std::string& program,
         std::vector<vk::Binding> bindings, std::vector<uint32_t> specialization,
         uint32_t push_bytes);
    void bind(const ResourceTable& table) { table.bind_all(*set_); }
    // Workgroups of gpu::kRenderGroupSize for `items`, as a 2D grid past the device's
    // per-dimension limit (dispatch.glsl reads it back as one range). Sets push.item_count to
    // `items` and, with `interleave`, push.pass_arg0 to the group stride pass_item() takes.
    void dispatch(vk::CommandBatch& batch, uint32_t items, gpu::PassPush push, bool interleave,
                  const char* label) const;
    const vk::DescriptorSet& set() const { return *set_; }
    const std::string& name() const { return name_; }

private:
    std::string name_;
    uint32_t max_groups_x_ = 0;
    std::shared_ptr<const vk::ComputePipeline> pipeline_;
    std::unique_ptr<vk::DescriptorSet> set_;
};

// A pass's binding `index` (gpu::kBinding*), its descriptor type from the list in bindings.h.
inline vk::Binding binding(uint32_t index) { return {index, gpu::descriptor_type(index)}; }

// A multiplier coprime with `groups` near groups * 0.618, for interleaved_group() in the
// passes: consecutive workgroups (one lavapipe thread's share) land far apart in the data.
uint32_t interleave_stride(uint32_t groups);

} // namespace fg::render
