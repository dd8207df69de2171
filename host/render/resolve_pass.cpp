// Pass 6 (shaders/passes/resolve.comp).
#include "render/passes.h"
#include "vk/command_batch.h"

namespace fg::render {

ResolvePass::ResolvePass(vk::Context& ctx, const Specialization& spec)
    : pass_(ctx, "resolve", "resolve",
            [&] {
                auto b = hair_bindings();
                // The GLSL declares both BVHs; absent ones get dummy views (scene_upload.h)
                // and specialization constants keep their traversal out of the program.
                for (auto x : skin_bindings()) b.push_back(x);
                for (auto x : hair_bvh_bindings()) b.push_back(x);
                for (auto x : environment_bindings()) b.push_back(x);
                b.push_back(texel(gpu::kBindingSamplesTexel));
                b.push_back(texel(gpu::kBindingCacheTexel));
                b.push_back(texel(gpu::kBindingReferenceTexel));
                b.push_back(storage(gpu::kBindingPixels));
                b.push_back(storage(gpu::kBindingCounters));
                return b;
            }(),
            spec, uint32_t(sizeof(gpu::PassPush))) {}

void ResolvePass::record(vk::CommandBatch& batch, const FrameShape& shape) const {
    pass_.dispatch(batch, shape.width * shape.height, {}, true, "resolve");
}

} // namespace fg::render
