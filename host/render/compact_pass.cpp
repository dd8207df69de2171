// Pass 4 (shaders/passes/compact.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

CompactPass::CompactPass(PipelineLibrary& pipelines)
    : compact_(pipelines, "compact", "compact",
               {binding(gpu::kBindingRequests), binding(gpu::kBindingGatherList)}, {},
               uint32_t(sizeof(gpu::PassPush))) {}

void CompactPass::bind(const ResourceTable& table) { compact_.bind(table); }

void CompactPass::record(vk::CommandBatch& batch, const FrameShape& shape) const {
    compact_.dispatch(batch, shape.cache_entries, {}, false, "compact");
}

} // namespace fg::render
