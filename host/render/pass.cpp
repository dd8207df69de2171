#include "render/pass.h"

#include "vk/spirv_registry.h"

#include <numeric>

namespace fg::render {

Pass::Pass(vk::Context& ctx, const std::string& name, const std::string& program,
           std::vector<vk::Binding> bindings, std::vector<uint32_t> specialization,
           uint32_t push_bytes)
    : name_(name) {
    vk::PipelineDesc desc{name, spirv::find(program), std::move(bindings), std::move(specialization),
                          push_bytes};
    pipeline_ = std::make_unique<vk::ComputePipeline>(ctx, desc);
    set_ = std::make_unique<vk::DescriptorSet>(ctx, *pipeline_);
}

uint32_t interleave_stride(uint32_t groups) {
    if (groups <= 2) return 1;
    uint32_t k = static_cast<uint32_t>(groups * 0.6180339887) | 1u;
    while (std::gcd(k, groups) != 1) k += 2;
    return k % groups == 0 ? 1 : k;
}

} // namespace fg::render
