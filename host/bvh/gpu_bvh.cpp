#include "bvh/gpu_bvh.h"

#include "bindings.h"
#include "bvh/bvh_pack.h"

#include <span>

namespace fg::bvh {
namespace {

template <class T>
void make_texels(vk::Context& ctx, const std::vector<T>& data, VkFormat format, const std::string& name,
                 vk::Buffer& buffer, vk::TexelView& view) {
    buffer = vk::Buffer(ctx, data.size() * sizeof(T), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                        vk::MemoryUse::Device, name);
    buffer.upload(std::span<const T>(data));
    view = vk::TexelView(ctx, buffer, format, name + " view");
}

} // namespace

GpuBvh upload_skin_bvh(vk::Context& ctx, const Bvh& bvh, const scene::Mesh& mesh, const std::string& name) {
    GpuBvh g;
    make_texels(ctx, pack_nodes(bvh).texels(), gpu::texel_format(gpu::kBindingSkinNodes), name + " nodes",
                g.node_buffer, g.nodes);
    make_texels(ctx, pack_triangles(bvh, mesh), gpu::texel_format(gpu::kBindingSkinTriangles), name + " triangles",
                g.prim_buffer, g.prims);
    return g;
}

GpuBvh upload_hair_bvh(vk::Context& ctx, const Bvh& bvh, const scene::Groom& groom, const std::string& name) {
    GpuBvh g;
    make_texels(ctx, pack_nodes(bvh).texels(), gpu::texel_format(gpu::kBindingHairNodes), name + " nodes",
                g.node_buffer, g.nodes);
    make_texels(ctx, pack_segments(bvh, groom), gpu::texel_format(gpu::kBindingHairSegments), name + " segments",
                g.prim_buffer, g.prims);
    make_texels(ctx, pack_segment_ids(bvh, groom), gpu::texel_format(gpu::kBindingHairSegmentIds), name + " segment ids",
                g.id_buffer, g.ids);
    return g;
}

} // namespace fg::bvh
