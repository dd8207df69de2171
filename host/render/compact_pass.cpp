// Pass 4 (shaders/passes/compact.comp and gather_size.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

CompactPass::CompactPass(vk::Context& ctx)
    : compact_(ctx, "compact", "compact",
               {storage(gpu::kBindingRequests), storage(gpu::kBindingGatherList)}, {},
               uint32_t(sizeof(gpu::PassPush))),
      size_(ctx, "gather size", "gather_size", {storage(gpu::kBindingGatherList)}, {}, 0) {}

void CompactPass::bind(const ResourceTable& table) {
    compact_.bind(table);
    size_.bind(table);
}

void CompactPass::record(vk::CommandBatch& batch, const FrameShape& shape) const {
    const uint32_t groups = vk::group_count(shape.cache_entries, gpu::kRenderGroupSize);
    gpu::PassPush push{0, shape.cache_entries, 0, 0};
    batch.dispatch(compact_.set(), push, groups, 1, 1, "compact");
    batch.dispatch(size_.set(), nullptr, 0, 1, 1, 1, nullptr);
}

} // namespace fg::render
