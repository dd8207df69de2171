// Pass 5 (shaders/passes/gather.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

GatherPass::GatherPass(PipelineLibrary& pipelines, const Specialization& spec)
    : pass_(pipelines, "gather", "gather",
            [&] {
                auto b = gathering_bindings();
                b.push_back(binding(gpu::kBindingEntryOwner));
                b.push_back(binding(gpu::kBindingGatherList));
                b.push_back(binding(gpu::kBindingCacheValues));
                b.push_back(binding(gpu::kBindingCounters));
                return b;
            }(),
            spec, uint32_t(sizeof(gpu::PassPush))) {}

void GatherPass::record(vk::CommandBatch& batch, uint32_t first, uint32_t count, uint32_t first_ray,
                        uint32_t rays) const {
    pass_.dispatch(batch, count, {first, 0, first_ray, rays}, false, "gather");
}

} // namespace fg::render
