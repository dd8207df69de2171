#include "render/resource_table.h"

#include "bindings.h"
#include "core/error.h"

#include <stdexcept>
#include <string>

namespace fg::render {
namespace {

const gpu::BindingInfo& listed(uint32_t binding) {
    const gpu::BindingInfo* info = gpu::binding_info(binding);
    if (!info)
        throw std::logic_error("binding " + std::to_string(binding) + " is not in bindings.h");
    return *info;
}

} // namespace

void ResourceTable::set(uint32_t binding, const vk::Buffer& buffer) {
    const gpu::BindingInfo& info = listed(binding);
    if (info.type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER)
        throw std::logic_error(std::string("binding ") + info.name + " takes a texel view, not a buffer");
    table_[binding] = &buffer;
}

void ResourceTable::set(uint32_t binding, const vk::TexelView& view) {
    const gpu::BindingInfo& info = listed(binding);
    if (info.type != VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER || view.format() != info.format)
        throw std::logic_error(std::string("binding ") + info.name +
                               " takes a buffer or a texel view of another format (bindings.h)");
    table_[binding] = &view;
}

void ResourceTable::bind_all(vk::DescriptorSet& set) const {
    for (const vk::Binding& b : set.pipeline().bindings()) {
        auto it = table_.find(b.index);
        if (it == table_.end())
            throw DeviceError("render pass '" + set.pipeline().name() + "': nothing to bind at " +
                              std::to_string(b.index));
        std::visit([&](auto* resource) { set.bind(b.index, *resource); }, it->second);
    }
}

} // namespace fg::render
