// Pass 5a (shaders/passes/skin_list.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

SkinListPass::SkinListPass(PipelineLibrary& pipelines)
    : pass_(pipelines, "skin list", "skin_list",
            {binding(gpu::kBindingSamplesTexel), binding(gpu::kBindingSkinList)}, {},
            uint32_t(sizeof(gpu::PassPush))) {}

void SkinListPass::record(vk::CommandBatch& batch, const FrameShape& shape) const {
    pass_.dispatch(batch, shape.width * shape.height * shape.spp, {}, false, "skin list");
}

} // namespace fg::render
