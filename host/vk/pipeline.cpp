#include "vk/pipeline.h"

#include "core/error.h"
#include "vk/buffer.h"
#include "vk/check.h"
#include "vk/context.h"

#include <algorithm>
#include <map>

namespace fg::vk {

ComputePipeline::ComputePipeline(Context& ctx, const PipelineDesc& desc)
    : ctx_(ctx), name_(desc.name), bindings_(desc.bindings), push_bytes_(desc.push_constant_bytes) {
    if (desc.spirv.empty()) throw DeviceError("pipeline '" + name_ + "' has no SPIR-V");
    VkDevice dev = ctx.device();
    std::vector<VkDescriptorSetLayoutBinding> lb;
    for (const Binding& b : bindings_)
        lb.push_back({b.index, b.type, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    VkDescriptorSetLayoutCreateInfo sli{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    sli.bindingCount = static_cast<uint32_t>(lb.size());
    sli.pBindings = lb.data();
    VkShaderModule module = VK_NULL_HANDLE;
    try {
        FG_VK_CHECK(vkCreateDescriptorSetLayout(dev, &sli, nullptr, &set_layout_));
        ctx.set_name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, reinterpret_cast<uint64_t>(set_layout_),
                     name_ + " set layout");
        VkPushConstantRange pcr{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_};
        VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pli.setLayoutCount = 1;
        pli.pSetLayouts = &set_layout_;
        pli.pushConstantRangeCount = push_bytes_ ? 1 : 0;
        pli.pPushConstantRanges = &pcr;
        FG_VK_CHECK(vkCreatePipelineLayout(dev, &pli, nullptr, &layout_));
        ctx.set_name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, reinterpret_cast<uint64_t>(layout_),
                     name_ + " layout");

        VkShaderModuleCreateInfo smi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        smi.codeSize = desc.spirv.size_bytes();
        smi.pCode = desc.spirv.data();
        FG_VK_CHECK(vkCreateShaderModule(dev, &smi, nullptr, &module));
        ctx.set_name(VK_OBJECT_TYPE_SHADER_MODULE, reinterpret_cast<uint64_t>(module), name_);

        std::vector<VkSpecializationMapEntry> entries;
        for (uint32_t i = 0; i < desc.specialization.size(); ++i)
            entries.push_back({i, i * 4u, 4u});
        VkSpecializationInfo spec{static_cast<uint32_t>(entries.size()), entries.data(),
                                  desc.specialization.size() * 4u, desc.specialization.data()};
        VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        ci.stage.module = module;
        ci.stage.pName = "main";
        ci.stage.pSpecializationInfo = entries.empty() ? nullptr : &spec;
        ci.layout = layout_;
        FG_VK_CHECK(vkCreateComputePipelines(dev, desc.cache, 1, &ci, nullptr, &pipeline_));
        ctx.set_name(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), name_);
        // A shader that does not match its layout is reported here; recording a dispatch with it
        // can crash the driver before any submission would be refused.
        ctx.check_validation("pipeline '" + name_ + "'");
    } catch (...) {
        if (pipeline_) vkDestroyPipeline(dev, pipeline_, nullptr);
        pipeline_ = VK_NULL_HANDLE;
        if (module) vkDestroyShaderModule(dev, module, nullptr);
        if (layout_) vkDestroyPipelineLayout(dev, layout_, nullptr);
        if (set_layout_) vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
        throw;
    }
    vkDestroyShaderModule(dev, module, nullptr);
}

ComputePipeline::~ComputePipeline() {
    vkDestroyPipeline(ctx_.device(), pipeline_, nullptr);
    vkDestroyPipelineLayout(ctx_.device(), layout_, nullptr);
    vkDestroyDescriptorSetLayout(ctx_.device(), set_layout_, nullptr);
}

DescriptorSet::DescriptorSet(Context& ctx, const ComputePipeline& pipeline)
    : ctx_(ctx), pipeline_(pipeline) {
    std::map<VkDescriptorType, uint32_t> counts;
    for (const Binding& b : pipeline.bindings()) ++counts[b.type];
    std::vector<VkDescriptorPoolSize> sizes;
    for (auto [type, n] : counts) sizes.push_back({type, n});
    VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pci.maxSets = 1;
    pci.poolSizeCount = static_cast<uint32_t>(sizes.size());
    pci.pPoolSizes = sizes.data();
    FG_VK_CHECK(vkCreateDescriptorPool(ctx.device(), &pci, nullptr, &pool_));
    ctx.set_name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, reinterpret_cast<uint64_t>(pool_),
                 pipeline.name() + " descriptor pool");
    VkDescriptorSetLayout layout = pipeline.set_layout();
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool_;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &layout;
    VkResult r = vkAllocateDescriptorSets(ctx.device(), &ai, &set_);
    if (r != VK_SUCCESS) {
        vkDestroyDescriptorPool(ctx.device(), pool_, nullptr);
        FG_VK_CHECK(r);
    }
    ctx.set_name(VK_OBJECT_TYPE_DESCRIPTOR_SET, reinterpret_cast<uint64_t>(set_),
                 pipeline.name() + " descriptors");
}

DescriptorSet::~DescriptorSet() { vkDestroyDescriptorPool(ctx_.device(), pool_, nullptr); }

VkDescriptorType DescriptorSet::type_of(uint32_t binding) const {
    for (const Binding& b : pipeline_.bindings())
        if (b.index == binding) return b.type;
    throw DeviceError("pipeline '" + pipeline_.name() + "' has no binding " + std::to_string(binding));
}

DescriptorSet& DescriptorSet::bind(uint32_t binding, const Buffer& buffer) {
    const VkDescriptorType type = type_of(binding);
    if (type != VK_DESCRIPTOR_TYPE_STORAGE_BUFFER && type != VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER)
        throw DeviceError("binding " + std::to_string(binding) + " of '" + pipeline_.name() +
                          "' is a texel buffer; bind a TexelView");
    if (type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER &&
        buffer.size() > ctx_.info().limits.maxStorageBufferRange)
        throw DeviceError("buffer '" + buffer.name() + "' (" + std::to_string(buffer.size() >> 20) +
                          " MiB) exceeds the device's maxStorageBufferRange (" +
                          std::to_string(ctx_.info().limits.maxStorageBufferRange >> 20) + " MiB)");
    VkDescriptorBufferInfo info{buffer.handle(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pBufferInfo = &info;
    vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
    written_.push_back(binding);
    return *this;
}

DescriptorSet& DescriptorSet::bind(uint32_t binding, const TexelView& view) {
    const VkDescriptorType type = type_of(binding);
    if (type != VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER)
        throw DeviceError("binding " + std::to_string(binding) + " of '" + pipeline_.name() +
                          "' is not a texel buffer");
    VkBufferView handle = view.handle();
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = binding;
    w.descriptorCount = 1;
    w.descriptorType = type;
    w.pTexelBufferView = &handle;
    vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
    written_.push_back(binding);
    return *this;
}

bool DescriptorSet::complete() const {
    return std::all_of(pipeline_.bindings().begin(), pipeline_.bindings().end(), [&](const Binding& b) {
        return std::find(written_.begin(), written_.end(), b.index) != written_.end();
    });
}

} // namespace fg::vk
