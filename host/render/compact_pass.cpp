// Pass 4 (shaders/passes/compact.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

CompactPass::CompactPass(vk::Context& ctx)
    : compact_(ctx, "compact", "compact",
               {storage(gpu::kBindingRequests), storage(gpu::kBindingGatherList)}, {},
               uint32_t(sizeof(gpu::PassPush))) {}

void CompactPass::bind(const ResourceTable& table) { compact_.bind(table); }

void CompactPass::record(vk::CommandBatch& batch, const FrameShape& shape) const {
    const uint32_t groups = vk::group_count(shape.cache_entries, gpu::kRenderGroupSize);
    gpu::PassPush push{0, shape.cache_entries, 0, 0};
    batch.dispatch(compact_.set(), push, groups, 1, 1, "compact");
}

} // namespace fg::render
