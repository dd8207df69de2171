// Pass 6 (shaders/passes/resolve.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

ResolvePass::ResolvePass(PipelineLibrary& pipelines, const Specialization& spec)
    : pass_(pipelines, "resolve", "resolve",
            [&] {
                // Traces nothing: hair and the environment, no BVH.
                auto b = hair_bindings();
                for (auto e : environment_bindings()) b.push_back(e);
                b.push_back(binding(gpu::kBindingSamplesTexel));
                b.push_back(binding(gpu::kBindingCacheTexel));
                b.push_back(binding(gpu::kBindingReferenceTexel));
                b.push_back(binding(gpu::kBindingSkinTexel));
                b.push_back(binding(gpu::kBindingPixels));
                b.push_back(binding(gpu::kBindingCounters));
                return b;
            }(),
            spec, uint32_t(sizeof(gpu::PassPush))) {}

void ResolvePass::record(vk::CommandBatch& batch, const FrameShape& shape) const {
    pass_.dispatch(batch, shape.width * shape.height, {}, true, "resolve");
}

} // namespace fg::render
