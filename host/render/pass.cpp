#include "render/pass.h"

#include "vk/command_batch.h"
#include "vk/context.h"
#include "vk/spirv_registry.h"

#include <algorithm>
#include <numeric>

namespace fg::render {

Pass::Pass(PipelineLibrary& pipelines, const std::string& name, const std::string& program,
           std::vector<vk::Binding> bindings, std::vector<uint32_t> specialization,
           uint32_t push_bytes)
    : name_(name), max_groups_x_(pipelines.context().info().limits.maxComputeWorkGroupCount[0]) {
    vk::PipelineDesc desc{name, spirv::find(program), std::move(bindings), std::move(specialization),
                          push_bytes};
    pipeline_ = pipelines.get(program, desc);
    set_ = std::make_unique<vk::DescriptorSet>(pipelines.context(), *pipeline_);
}

void Pass::dispatch(vk::CommandBatch& batch, uint32_t items, gpu::PassPush push, bool interleave,
                    const char* label) const {
    const uint32_t groups = vk::group_count(items, gpu::kRenderGroupSize);
    const uint32_t gx = std::min(groups, max_groups_x_);
    const uint32_t gy = gx ? (groups + gx - 1) / gx : 0;
    push.item_count = items;
    if (interleave) push.pass_arg0 = interleave_stride(gx * gy);
    batch.dispatch(*set_, push, gx, gy, 1, label);
}

uint32_t interleave_stride(uint32_t groups) {
    if (groups <= 2) return 1;
    uint32_t k = static_cast<uint32_t>(groups * 0.6180339887) | 1u;
    while (std::gcd(k, groups) != 1) k += 2;
    return k % groups == 0 ? 1 : k;
}

} // namespace fg::render
