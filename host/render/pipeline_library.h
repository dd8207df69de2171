#pragma once
// The compute pipelines of a scene's renderers, built once per distinct (program,
// specialization, bindings) and shared: a renderer for new settings reuses every pipeline
// whose specialization constants did not change (ray counts, densities and spp are uniforms,
// so most settings keys build none). Held by the GpuScene, whose features (skin, environment
// kind) the specializations carry.
#include "render/pipeline_cache.h"
#include "vk/pipeline.h"

#include <filesystem>

#include <compare>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fg::render {

class PipelineLibrary {
public:
    // cache_file: where compiled pipelines persist between runs (empty: nowhere;
    // render/pipeline_cache.h).
    explicit PipelineLibrary(vk::Context& ctx, std::filesystem::path cache_file = {})
        : ctx_(ctx), cache_(ctx, std::move(cache_file)) {}
    vk::Context& context() const { return ctx_; }
    // The pipeline of `program` (an embedded SPIR-V name) for `desc`, built on first use.
    std::shared_ptr<const vk::ComputePipeline> get(const std::string& program, const vk::PipelineDesc& desc);
    std::size_t size() const { return pipelines_.size(); }
    const PipelineCache& cache() const { return cache_; }

private:
    struct Key {
        std::string program, name;
        std::vector<uint32_t> specialization;
        std::vector<std::pair<uint32_t, uint32_t>> bindings; // index, descriptor type
        uint32_t push_bytes = 0;
        auto operator<=>(const Key&) const = default;
    };
    vk::Context& ctx_;
    PipelineCache cache_; // before pipelines_: it outlives them, and saves what they compiled
    std::map<Key, std::shared_ptr<const vk::ComputePipeline>> pipelines_;
};

} // namespace fg::render
