// Pass 3 (shaders/passes/request.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

RequestPass::RequestPass(PipelineLibrary& pipelines, const Specialization& spec)
    : pass_(pipelines, "request", "request",
            [] {
                auto b = hair_bindings();
                b.push_back(binding(gpu::kBindingSamplesTexel));
                b.push_back(binding(gpu::kBindingRequests));
                b.push_back(binding(gpu::kBindingRequestsTexel));
                return b;
            }(),
            spec, uint32_t(sizeof(gpu::PassPush))) {}

void RequestPass::record(vk::CommandBatch& batch, const FrameShape& shape) const {
    pass_.dispatch(batch, uint32_t(shape.samples()), {}, true, "request");
}

} // namespace fg::render
