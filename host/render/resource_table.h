#pragma once
// Binding index -> the buffer or texel view bound there, for every render pass. Passes list the
// bindings they declare; the table fills their descriptor sets, so a binding number is written
// once (render_layout.h / bindings.h) and resolved in one place.
#include "vk/buffer.h"
#include "vk/pipeline.h"

#include <map>
#include <variant>

namespace fg::render {

class ResourceTable {
public:
    void set(uint32_t binding, const vk::Buffer& buffer) { table_[binding] = &buffer; }
    void set(uint32_t binding, const vk::TexelView& view) { table_[binding] = &view; }
    // Writes every binding of the set's pipeline; throws naming a missing one.
    void bind_all(vk::DescriptorSet& set) const;

private:
    std::map<uint32_t, std::variant<const vk::Buffer*, const vk::TexelView*>> table_;
};

} // namespace fg::render
