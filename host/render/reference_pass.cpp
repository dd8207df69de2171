// Reference mode (shaders/passes/reference_gather.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

ReferencePass::ReferencePass(PipelineLibrary& pipelines, const Specialization& spec)
    : pass_(pipelines, "reference gather", "reference_gather",
            [] {
                auto b = gathering_bindings();
                b.push_back(binding(gpu::kBindingSamplesTexel));
                b.push_back(binding(gpu::kBindingReferenceValues));
                b.push_back(binding(gpu::kBindingCounters));
                return b;
            }(),
            spec, uint32_t(sizeof(gpu::PassPush))) {}

void ReferencePass::record(vk::CommandBatch& batch, uint32_t first, uint32_t count,
                           uint32_t first_ray, uint32_t rays) const {
    pass_.dispatch(batch, count, {first, 0, first_ray, rays}, false, "reference gather");
}

} // namespace fg::render
