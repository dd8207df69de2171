#include "render/resource_table.h"

#include "core/error.h"

namespace fg::render {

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
