#include "render/pipeline_library.h"

namespace fg::render {

std::shared_ptr<const vk::ComputePipeline> PipelineLibrary::get(const std::string& program,
                                                                const vk::PipelineDesc& desc) {
    Key key{program, desc.name, desc.specialization, {}, desc.push_constant_bytes};
    for (const vk::Binding& b : desc.bindings) key.bindings.emplace_back(b.index, uint32_t(b.type));
    auto it = pipelines_.find(key);
    if (it == pipelines_.end()) {
        vk::PipelineDesc with_cache = desc;
        with_cache.cache = cache_.handle();
        it = pipelines_.emplace(std::move(key), std::make_shared<vk::ComputePipeline>(ctx_, with_cache)).first;
    }
    return it->second;
}

} // namespace fg::render
