#pragma once
// A compute pipeline built from an embedded SPIR-V program, its descriptor set layout (from the
// binding constants in shaders/shared/bindings.h), specialization constants for what a scene
// fixes and a push-constant range for what changes per dispatch.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fg::vk {

class Context;
class Buffer;
class TexelView;

struct Binding {
    uint32_t index;
    VkDescriptorType type; // STORAGE_BUFFER, UNIFORM_BUFFER or UNIFORM_TEXEL_BUFFER
};

struct PipelineDesc {
    std::string name;                    // debug name and error messages
    std::span<const uint32_t> spirv;     // from fg::spirv::find()
    std::vector<Binding> bindings;       // all in set 0
    std::vector<uint32_t> specialization; // constant_id i takes specialization[i] (raw 32 bits)
    uint32_t push_constant_bytes = 0;
    VkPipelineCache cache = VK_NULL_HANDLE; // where the driver may find or keep the compiled code
};

class ComputePipeline {
public:
    ComputePipeline(Context& ctx, const PipelineDesc& desc);
    ~ComputePipeline();
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    VkPipeline handle() const { return pipeline_; }
    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSetLayout set_layout() const { return set_layout_; }
    const std::vector<Binding>& bindings() const { return bindings_; }
    uint32_t push_constant_bytes() const { return push_bytes_; }
    const std::string& name() const { return name_; }

private:
    Context& ctx_;
    std::string name_;
    std::vector<Binding> bindings_;
    uint32_t push_bytes_ = 0;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

// One descriptor set for one pipeline, from its own small pool. Every binding of the pipeline
// must be written before a dispatch uses it (checked in CommandBatch::dispatch).
class DescriptorSet {
public:
    DescriptorSet(Context& ctx, const ComputePipeline& pipeline);
    ~DescriptorSet();
    DescriptorSet(const DescriptorSet&) = delete;
    DescriptorSet& operator=(const DescriptorSet&) = delete;

    DescriptorSet& bind(uint32_t binding, const Buffer& buffer);
    DescriptorSet& bind(uint32_t binding, const TexelView& view);
    VkDescriptorSet handle() const { return set_; }
    bool complete() const;
    const ComputePipeline& pipeline() const { return pipeline_; }

private:
    VkDescriptorType type_of(uint32_t binding) const;
    Context& ctx_;
    const ComputePipeline& pipeline_;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    std::vector<uint32_t> written_;
};

} // namespace fg::vk
