#pragma once
// The host side of each render pass (shaders/passes/<name>.comp), one class per file:
// visibility_pass.cpp, request_pass.cpp, compact_pass.cpp, gather_pass.cpp, reference_pass.cpp,
// skin_shade_pass.cpp, resolve_pass.cpp.
// Each knows its bindings and its dispatch size; the Renderer owns the buffers and the order.
#include "render/pass.h"
#include "render_layout.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fg::vk {
class CommandBatch;
class Buffer;
} // namespace fg::vk

namespace fg::render {

using Specialization = std::vector<uint32_t>; // indexed by kSpec* (render_layout.h)

struct FrameShape {
    uint32_t width = 0, height = 0, spp = 0;
    uint32_t point_count = 0;
    uint32_t cache_entries = 0;
    uint64_t samples() const { return uint64_t(width) * height * spp; }
    uint32_t skin_tiles() const {
        return ((width + gpu::kSkinTileSize - 1) / gpu::kSkinTileSize) *
               ((height + gpu::kSkinTileSize - 1) / gpu::kSkinTileSize);
    }
};

// Hair segments drawn in pieces in a frame (VisibilityPass::plan_pieces).
struct VisibilityPieces {
    uint32_t segments = 0, pieces = 0;
};

// The list of segments drawn in pieces for `points` hair points: at most one entry per point.
inline uint64_t big_segment_list_bytes(std::size_t points) {
    return sizeof(gpu::BigSegmentHeader) + uint64_t(std::max<std::size_t>(points, 1)) * 8;
}

// Pass 1 and 2: skin camera rays (closest hit), then hair segments rasterized over them.
class VisibilityPass {
public:
    VisibilityPass(PipelineLibrary& pipelines, const Specialization& spec, bool has_skin, bool has_hair);
    void bind(const ResourceTable& table);
    // Skin, then every hair segment small enough for one invocation; the others are listed in
    // `big_segments` (render_layout.h, BigSegmentHeader) for record_pieces.
    void record(vk::CommandBatch& batch, const FrameShape& shape, const vk::Buffer& samples,
                const vk::Buffer& big_segments) const;
    // After record() has run: reads the list back and rewrites its piece counts as first-piece
    // offsets (an exclusive prefix sum, render_layout.h) for record_pieces. Throws
    // DeviceError on a list longer than the hair's points or pieces past 2^32.
    static VisibilityPieces plan_pieces(vk::Buffer& big_segments, std::size_t points);
    // The listed segments' `pieces` pieces, once plan_pieces has made the list's offsets.
    void record_pieces(vk::CommandBatch& batch, uint32_t pieces) const;

private:
    std::unique_ptr<Pass> skin_, tiles_, hair_;
};

// Pass 3: hair samples mark the cache entries they read.
class RequestPass {
public:
    RequestPass(PipelineLibrary& pipelines, const Specialization& spec);
    void bind(const ResourceTable& table) { pass_.bind(table); }
    void record(vk::CommandBatch& batch, const FrameShape& shape) const;

private:
    Pass pass_;
};

// Pass 4: requested entries -> gather list.
class CompactPass {
public:
    CompactPass(PipelineLibrary& pipelines);
    void bind(const ResourceTable& table);
    void record(vk::CommandBatch& batch, const FrameShape& shape) const;

private:
    Pass compact_;
};

// Pass 5: cone-shell gathers for every listed cache entry.
class GatherPass {
public:
    GatherPass(PipelineLibrary& pipelines, const Specialization& spec);
    void bind(const ResourceTable& table) { pass_.bind(table); }
    // Gathers list slots [first, first + count), rays [first_ray, first_ray + rays) of each lobe
    // (at most kGatherRaysPerDispatch; the first dispatch, first_ray 0, starts the sums).
    void record(vk::CommandBatch& batch, uint32_t first, uint32_t count, uint32_t first_ray,
                uint32_t rays) const;

private:
    Pass pass_;
};

// Reference mode, instead of passes 3-5: gathers per hair sample and lobe.
class ReferencePass {
public:
    ReferencePass(PipelineLibrary& pipelines, const Specialization& spec);
    void bind(const ResourceTable& table) { pass_.bind(table); }
    // Items [first, first + count) of the 2 * samples (sample, lobe) pairs, rays as GatherPass.
    void record(vk::CommandBatch& batch, uint32_t first, uint32_t count, uint32_t first_ray,
                uint32_t rays) const;

private:
    Pass pass_;
};

// Skin samples gather their own rays (pass 5b, only when the scene has skin).
// Pass 5a: the samples whose record is skin, listed for skin shading.
class SkinListPass {
public:
    explicit SkinListPass(PipelineLibrary& pipelines);
    void bind(const ResourceTable& table) { pass_.bind(table); }
    // The list's header must be zero (count) before.
    void record(vk::CommandBatch& batch, const FrameShape& shape) const;

private:
    Pass pass_;
};

class SkinShadePass {
public:
    SkinShadePass(PipelineLibrary& pipelines, const Specialization& spec);
    void bind(const ResourceTable& table) { pass_.bind(table); }
    // Listed skin samples [first, first + count), their rays [first_ray, first_ray + kGatherRaysPerDispatch)
    // (the first dispatch, first_ray 0, starts the sums).
    void record(vk::CommandBatch& batch, uint32_t first, uint32_t count, uint32_t first_ray) const;

private:
    Pass pass_;
};

// Pass 6: samples -> pixels (cache interpolation or reference gathers, skin values, filter).
class ResolvePass {
public:
    ResolvePass(PipelineLibrary& pipelines, const Specialization& spec);
    void bind(const ResourceTable& table) { pass_.bind(table); }
    void record(vk::CommandBatch& batch, const FrameShape& shape) const;

private:
    Pass pass_;
};

// Bindings every pass that reads hair declares.
std::vector<vk::Binding> hair_bindings();
// Bindings of the skin BVH and its shading normals, and of the hair BVH.
std::vector<vk::Binding> skin_bindings();
std::vector<vk::Binding> hair_bvh_bindings();
std::vector<vk::Binding> environment_bindings();
// Everything a pass that gathers declares: hair, both BVHs (dummies where the scene lacks one;
// specialization constants keep their traversal out of the program) and the environment.
std::vector<vk::Binding> gathering_bindings();

} // namespace fg::render
