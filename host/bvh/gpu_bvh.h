#pragma once
// A BVH on the device: its node and primitive texel buffers (bvh_layout.h), ready to bind at
// kBindingSkinNodes/kBindingSkinTriangles or kBindingHairNodes/kBindingHairSegments/
// kBindingHairSegmentIds (bindings.h). Throws fg::DeviceError when a buffer exceeds the device's
// maxTexelBufferElements or memory.
#include "bvh/bvh.h"
#include "scene/groom.h"
#include "scene/mesh.h"
#include "vk/buffer.h"

#include <string>

namespace fg::vk {
class Context;
}

namespace fg::bvh {

struct GpuBvh {
    vk::Buffer node_buffer;
    vk::TexelView nodes;      // RGBA32UI: the grid, then the nodes
    vk::Buffer prim_buffer;
    vk::TexelView prims;      // RGBA32F: triangles or segments
    vk::Buffer id_buffer;     // hair only
    vk::TexelView ids;        // RG32UI: segment id, strand
    VkDeviceSize bytes() const {
        return node_buffer.size() + prim_buffer.size() + (id_buffer.valid() ? id_buffer.size() : 0);
    }
};

GpuBvh upload_skin_bvh(vk::Context& ctx, const Bvh& bvh, const scene::Mesh& mesh, const std::string& name);
GpuBvh upload_hair_bvh(vk::Context& ctx, const Bvh& bvh, const scene::Groom& groom, const std::string& name);

} // namespace fg::bvh
