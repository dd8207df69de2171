// Binding lists shared by several passes (passes.h).
#include "bindings.h"
#include "render/passes.h"

namespace fg::render {

std::vector<vk::Binding> hair_bindings() {
    return {binding(gpu::kBindingFrame),          binding(gpu::kBindingHairPoints),
            binding(gpu::kBindingHairFrames),       binding(gpu::kBindingHairTangents),
            binding(gpu::kBindingPointStrand),      binding(gpu::kBindingStrands),
            binding(gpu::kBindingStrandNormals),    binding(gpu::kBindingStrandCache)};
}

std::vector<vk::Binding> skin_bindings() {
    return {binding(gpu::kBindingSkinNodes), binding(gpu::kBindingSkinTriangles),
            binding(gpu::kBindingSkinNormals)};
}

std::vector<vk::Binding> hair_bvh_bindings() {
    return {binding(gpu::kBindingHairNodes), binding(gpu::kBindingHairSegments),
            binding(gpu::kBindingHairSegmentIds)};
}

std::vector<vk::Binding> environment_bindings() { return {binding(gpu::kBindingEnvironmentMap)}; }

std::vector<vk::Binding> gathering_bindings() {
    auto b = hair_bindings();
    for (auto list : {skin_bindings(), hair_bvh_bindings(), environment_bindings()})
        b.insert(b.end(), list.begin(), list.end());
    b.push_back(binding(gpu::kBindingStrandLayer)); // the auto layer (hair_gather.glsl)
    b.push_back(binding(gpu::kBindingSkinLayer));
    b.push_back(binding(gpu::kBindingLayerCalibration));
    b.push_back(binding(gpu::kBindingLayerBricks)); // the grid layer (lib/layer_grid.glsl)
    b.push_back(binding(gpu::kBindingLayerVoxels));
    b.push_back(binding(gpu::kBindingRayCull)); // lib/ray_cull.glsl, in hair_gather.glsl
    return b;
}

} // namespace fg::render
