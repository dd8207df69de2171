#pragma once
// Binding index -> the buffer or texel view bound there, for every render pass. Passes list the
// bindings they declare; the table fills their descriptor sets, so a binding number is written
// once (bindings.h) and resolved in one place.
#include "vk/buffer.h"
#include "vk/pipeline.h"

#include <map>
#include <variant>

namespace fg::render {

class ResourceTable {
public:
    // Each checks the resource against the binding's entry in bindings.h (a buffer for a
    // storage or uniform binding, a texel view of the listed format for a texel one) and
    // throws std::logic_error naming the binding otherwise.
    void set(uint32_t binding, const vk::Buffer& buffer);
    void set(uint32_t binding, const vk::TexelView& view);
    // Writes every binding of the set's pipeline; throws naming a missing one.
    void bind_all(vk::DescriptorSet& set) const;

private:
    std::map<uint32_t, std::variant<const vk::Buffer*, const vk::TexelView*>> table_;
};

} // namespace fg::render
