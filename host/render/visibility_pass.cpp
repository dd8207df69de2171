// Passes 1 and 2 (shaders/passes/visibility_skin.comp, visibility_hair.comp).
#include "bindings.h"
#include "core/error.h"
#include "render/passes.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace fg::render {

VisibilityPass::VisibilityPass(PipelineLibrary& pipelines, const Specialization& spec, bool has_skin,
                               bool has_hair) {
    if (has_skin) {
        auto b = hair_bindings();
        for (auto x : skin_bindings()) b.push_back(x);
        b.push_back(binding(gpu::kBindingSamples));
        skin_ = std::make_unique<Pass>(pipelines, "visibility (skin)", "visibility_skin", b, spec,
                                       uint32_t(sizeof(gpu::PassPush)));
        auto tb = hair_bindings();
        tb.push_back(binding(gpu::kBindingSamplesTexel));
        tb.push_back(binding(gpu::kBindingSkinTiles));
        tiles_ = std::make_unique<Pass>(pipelines, "skin tiles", "skin_tiles", tb, spec,
                                        uint32_t(sizeof(gpu::PassPush)));
    }
    if (has_hair) {
        auto b = hair_bindings();
        b.push_back(binding(gpu::kBindingSamples));
        b.push_back(binding(gpu::kBindingSamplesTexel));
        b.push_back(binding(gpu::kBindingSkinTiles));
        b.push_back(binding(gpu::kBindingCounters));
        b.push_back(binding(gpu::kBindingBigSegments));
        hair_ = std::make_unique<Pass>(pipelines, "visibility (hair)", "visibility_hair", b, spec,
                                       uint32_t(sizeof(gpu::PassPush)));
    }
}

void VisibilityPass::bind(const ResourceTable& table) {
    if (skin_) skin_->bind(table);
    if (tiles_) tiles_->bind(table);
    if (hair_) hair_->bind(table);
}

void VisibilityPass::record(vk::CommandBatch& batch, const FrameShape& shape,
                            const vk::Buffer& samples, const vk::Buffer& big_segments) const {
    // Empty records first; the skin pass overwrites every sample, so it needs no clear.
    if (!skin_) batch.fill(samples, 0xffffffffu);
    if (skin_) {
        skin_->dispatch(batch, uint32_t(shape.samples()), {}, true, "visibility skin");
        tiles_->dispatch(batch, shape.skin_tiles(), {}, false, "skin tiles");
    }
    if (!hair_) return;
    batch.fill(big_segments, 0u, 0, sizeof(gpu::BigSegmentHeader)); // the renderer reads it back
    if (shape.point_count > 1) hair_->dispatch(batch, shape.point_count, {}, true, "visibility hair");
}

VisibilityPieces VisibilityPass::plan_pieces(vk::Buffer& big_segments, std::size_t points) {
    gpu::BigSegmentHeader header{};
    big_segments.download(&header, sizeof(header));
    if (header.count == 0) return {};
    if (header.count >= std::max<std::size_t>(points, 1))
        throw DeviceError("render: hair visibility listed " + std::to_string(header.count) +
                          " segments for pieces, more than the hair has (the device returned "
                          "garbage)");
    std::vector<glm::uvec2> list(header.count); // (segment, pieces), then (segment, first piece)
    const VkDeviceSize bytes = list.size() * sizeof(glm::uvec2);
    big_segments.download(list.data(), bytes, sizeof(header));
    uint64_t pieces = 0;
    for (glm::uvec2& e : list) {
        const uint32_t n = e.y;
        e.y = static_cast<uint32_t>(pieces);
        pieces += n;
    }
    if (pieces > 0xffffffffull)
        throw DeviceError("render: the hair's visibility needs " + std::to_string(pieces) +
                          " pieces of work, more than one dispatch can count (2^32): lower the "
                          "samples per pixel or the resolution");
    big_segments.upload(list.data(), bytes, sizeof(header));
    return {header.count, static_cast<uint32_t>(pieces)};
}

void VisibilityPass::record_pieces(vk::CommandBatch& batch, uint32_t pieces) const {
    gpu::PassPush push{};
    push.pass_arg1 = 1u; // pieces of the listed segments
    if (hair_ && pieces > 0) hair_->dispatch(batch, pieces, push, true, "visibility hair pieces");
}

} // namespace fg::render
