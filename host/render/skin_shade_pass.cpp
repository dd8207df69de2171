// Pass 5b (shaders/passes/skin_shade.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

SkinShadePass::SkinShadePass(PipelineLibrary& pipelines, const Specialization& spec)
    : pass_(pipelines, "skin shade", "skin_shade",
            [] {
                auto b = gathering_bindings();
                b.push_back(binding(gpu::kBindingSamplesTexel));
                b.push_back(binding(gpu::kBindingSkinValues));
                b.push_back(binding(gpu::kBindingCounters));
                b.push_back(binding(gpu::kBindingSkinList));
                return b;
            }(),
            spec, uint32_t(sizeof(gpu::PassPush))) {}

void SkinShadePass::record(vk::CommandBatch& batch, uint32_t first, uint32_t count,
                           uint32_t first_ray) const {
    pass_.dispatch(batch, count, {first, 0, 0, first_ray}, true, "skin shade");
}

} // namespace fg::render
