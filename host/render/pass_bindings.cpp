// Binding lists shared by several passes (passes.h).
#include "bindings.h"
#include "environment_bindings.h"
#include "render/passes.h"

namespace fg::render {

std::vector<vk::Binding> hair_bindings() {
    return {uniform(gpu::kBindingFrame),          texel(gpu::kBindingHairPoints),
            texel(gpu::kBindingHairFrames),       texel(gpu::kBindingHairTangents),
            texel(gpu::kBindingPointStrand),      texel(gpu::kBindingStrands),
            texel(gpu::kBindingStrandNormals),    texel(gpu::kBindingStrandCache)};
}

std::vector<vk::Binding> skin_bindings() {
    return {texel(gpu::kBindingSkinNodes), texel(gpu::kBindingSkinTriangles),
            texel(gpu::kBindingSkinNormals)};
}

std::vector<vk::Binding> hair_bvh_bindings() {
    return {texel(gpu::kBindingHairNodes), texel(gpu::kBindingHairSegments),
            texel(gpu::kBindingHairSegmentIds)};
}

std::vector<vk::Binding> environment_bindings() { return {texel(gpu::kBindingEnvironmentMap)}; }

std::vector<vk::Binding> gathering_bindings() {
    auto b = hair_bindings();
    for (auto list : {skin_bindings(), hair_bvh_bindings(), environment_bindings()})
        b.insert(b.end(), list.begin(), list.end());
    b.push_back(texel(gpu::kBindingRayCull)); // lib/ray_cull.glsl, in hair_gather.glsl
    return b;
}

} // namespace fg::render
