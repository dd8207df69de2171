#include "render/renderer.h"

#include "bindings.h"
#include "core/error.h"
#include "core/ms_since.h"
#include "image/gpu_environment.h"
#include "render/occlusion_grid.h"
#include "vk/context.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>

namespace fg::render {

struct Renderer::PerFrame {
    uint32_t samples = 0, pixels = 0, entries = 0; // capacities
    vk::Buffer uniforms;
    vk::TexelBuffer strand_cache, entry_owner;
    vk::TexelBuffer samples_buffer;   // written as storage u64, read as RG32UI texels
    vk::TexelBuffer requests;         // uint per cache entry, set by atomics, read as texels
    vk::Buffer gather_list, pixel_buffer, counters, skin_tiles;
    vk::Buffer big_segments;          // hair visibility's segments drawn in pieces
    vk::TexelBuffer cache_values;     // vec4 per cache entry
    vk::TexelBuffer reference_values; // reference mode: vec4 per sample and lobe
    vk::TexelBuffer skin_values;      // with skin: vec4 per sample
    vk::Buffer skin_list;             // with skin: GatherListHeader + a sample index per sample
    uint32_t reference_samples = 0, skin_samples = 0;
};

namespace {

uint32_t as_bool(bool b) { return b ? 1u : 0u; }

uint32_t checked_u32(uint64_t v, const char* what) {
    if (v > 0xffffffffull) throw InputError(std::string(what) + " exceeds 2^32");
    return static_cast<uint32_t>(v);
}

} // namespace

Renderer::Renderer(vk::Context& ctx, const RenderScene& scene, const Quality& quality)
    : Renderer(ctx, std::make_shared<GpuScene>(ctx, scene), scene, quality) {
    // The scene's uploads were this renderer's too.
    setup_.skin_ms = gpu_->times().skin_ms;
    setup_.total_ms += gpu_->times().construct_ms;
}

Renderer::Renderer(vk::Context& ctx, std::shared_ptr<GpuScene> gpu_scene,
                   const RenderScene& settings, const Quality& quality)
    : ctx_(ctx), gpu_(std::move(gpu_scene)), material_(settings.hair_material),
      occlusion_(settings.occlusion), skin_albedo_(settings.skin_albedo), quality_(quality),
      frame_(std::make_unique<PerFrame>()) {
    const auto t_start = std::chrono::steady_clock::now();
    const uint32_t side = static_cast<uint32_t>(std::lround(std::sqrt(double(quality.spp))));
    if (quality.spp == 0 || side * side != quality.spp || quality.spp > 256)
        throw InputError("render: samples per pixel must be a square number in [1, 256], got " +
                         std::to_string(quality.spp));
    has_skin_ = gpu_->has_skin();
    has_hair_ = gpu_->has_hair();
    raytraced_ = occlusion_.mode == OcclusionMode::Raytraced && has_hair_;
    const HairMaterial& m = material_;
    const bool specular = quality.specular_rays > 0 && glm::length(m.ks) > 0.0f;

    spec_.assign(gpu::kSpecCount, 0u);
    spec_[gpu::kSpecHasSkin] = as_bool(has_skin_);
    const bool density_auto = occlusion_.density_auto && occlusion_.mode == OcclusionMode::Volumetric;
    spec_[gpu::kSpecOcclusionMode] =
        occlusion_.mode == OcclusionMode::None ||
                (density_auto ? occlusion_.density_scale <= 0.0f : occlusion_.density <= 0.0f)
            ? gpu::kOcclusionNone
            : (raytraced_ ? gpu::kOcclusionRaytraced : gpu::kOcclusionVolumetric);
    spec_[gpu::kSpecLobeModel] =
        m.model == LobeModel::KajiyaKay ? gpu::kLobeKajiyaKay : gpu::kLobeConeShell;
    spec_[gpu::kSpecDiffuseIS] = as_bool(m.diffuse_importance);
    spec_[gpu::kSpecSpecularIS] = as_bool(m.specular_importance);
    spec_[gpu::kSpecHasSpecular] = as_bool(specular);
    spec_[gpu::kSpecSkinOcclusion] = as_bool(has_skin_ && occlusion_.skin);
    spec_[gpu::kSpecReference] = as_bool(!quality.use_cache);
    spec_[gpu::kSpecDensityAuto] =
        as_bool(density_auto && spec_[gpu::kSpecOcclusionMode] == gpu::kOcclusionVolumetric);
    spec_[gpu::kSpecEnvironmentKind] = gpu_->environment().params().kind;
    // The hybrid: only where the layer is applied to hair rays (volumetric, layer on).
    near_field_ = spec_[gpu::kSpecOcclusionMode] == gpu::kOcclusionVolumetric && has_hair_ &&
                  occlusion_.near_distance > 0.0f;
    spec_[gpu::kSpecNearField] = as_bool(near_field_);
    layer_grid_ = spec_[gpu::kSpecDensityAuto] && occlusion_.layer_grid;
    spec_[gpu::kSpecLayerGrid] = as_bool(layer_grid_);

    // Culling tests gather rays against the skin: only where they trace it.
    const bool cull = quality.cull_rays && spec_[gpu::kSpecSkinOcclusion] && gpu_->can_cull_rays();
    spec_[gpu::kSpecRayCull] = as_bool(cull);

    // The specialization is complete: the passes' pipelines (a shader compile each on lavapipe,
    // on one thread) are built on a thread of their own while this one builds the scene's tables,
    // whose serial parts leave a core free. Only that thread uses the pipeline library meanwhile;
    // the tables' uploads use the queue, the pipelines do not.
    std::future<double> passes = std::async(std::launch::async, [this, &quality] {
        const auto t_pipelines = std::chrono::steady_clock::now();
        visibility_ = std::make_unique<VisibilityPass>(gpu_->pipelines(), spec_, has_skin_, has_hair_);
        if (has_hair_ && quality.use_cache) {
            request_ = std::make_unique<RequestPass>(gpu_->pipelines(), spec_);
            compact_ = std::make_unique<CompactPass>(gpu_->pipelines());
            gather_ = std::make_unique<GatherPass>(gpu_->pipelines(), spec_);
        }
        if (!quality.use_cache) reference_ = std::make_unique<ReferencePass>(gpu_->pipelines(), spec_);
        if (has_skin_) {
            skin_list_ = std::make_unique<SkinListPass>(gpu_->pipelines());
            skin_shade_ = std::make_unique<SkinShadePass>(gpu_->pipelines(), spec_);
        }
        resolve_ = std::make_unique<ResolvePass>(gpu_->pipelines(), spec_);
        return ms_since(t_pipelines);
    });
    const GpuSceneTimes before = gpu_->times();
    if (raytraced_ || near_field_) gpu_->ensure_hair_bvh();
    if (spec_[gpu::kSpecDensityAuto]) {
        const float near = near_field_ ? occlusion_.near_distance : 0.0f;
        gpu_->ensure_auto_layer(near, near * occlusion_.layer_thickness, layer_grid_, occlusion_.layer_thickness);
    }
    if (cull) gpu_->ensure_ray_cull();
    gpu_->bind(table_, raytraced_ || near_field_, spec_[gpu::kSpecDensityAuto] != 0, cull,
               near_field_ ? occlusion_.near_distance : 0.0f, layer_grid_);
    const GpuSceneTimes& after = gpu_->times();
    setup_.hair_bvh_ms = after.hair_bvh_ms - before.hair_bvh_ms;
    setup_.auto_layer_ms = after.auto_layer_ms - before.auto_layer_ms;
    setup_.cull_masks_ms = after.ray_cull_ms - before.ray_cull_ms;
    setup_.pipelines_ms = passes.get(); // (an exception of that thread's rethrown here)
    setup_.total_ms = ms_since(t_start);
}

Renderer::~Renderer() = default;

void Renderer::ensure_frame_buffers(uint32_t samples, uint32_t pixels, uint32_t entries) {
    PerFrame& f = *frame_;
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Every per-frame buffer against the device's limits before any is allocated: exceeding
    // one is a device failure (exit 3) that a smaller render avoids.
    const uint64_t limit = ctx_.info().limits.maxStorageBufferRange;
    const struct {
        const char* what;
        uint64_t bytes;
    } needs[] = {{"visibility records (8 bytes per sample)", uint64_t(samples) * 8},
                 {"pixels (56 bytes per pixel)", uint64_t(pixels) * sizeof(gpu::PixelOut)},
                 {"cache values (16 bytes per cache point)", uint64_t(std::max(entries, 1u)) * 16},
                 {"reference values (32 bytes per sample)",
                  quality_.use_cache ? 0 : uint64_t(samples) * 32},
                 {"skin values (16 bytes per sample)", has_skin_ ? uint64_t(samples) * 16 : 0},
                 {"skin sample list (4 bytes per sample)", has_skin_ ? uint64_t(samples) * 4 + 16 : 0},
                 {"list of hair segments drawn in pieces (8 bytes per hair point)",
                  big_segment_list_bytes(gpu_->hair().points.size())}};
    for (const auto& n : needs)
        if (n.bytes > limit)
            throw DeviceError("render: the " + std::string(n.what) + " need " +
                              std::to_string(n.bytes >> 20) + " MiB, more than the device's " +
                              std::to_string(limit >> 20) +
                              " MiB storage-buffer limit: lower the resolution or the samples "
                              "per pixel (or raise the cache densities)");
    if (samples > ctx_.info().limits.maxTexelBufferElements)
        throw DeviceError("render: " + std::to_string(samples) +
                          " samples exceed the device's texel-buffer limit of " +
                          std::to_string(ctx_.info().limits.maxTexelBufferElements) +
                          ": lower the resolution or the samples per pixel");
    if (!f.uniforms.valid())
        f.uniforms = vk::Buffer(ctx_, sizeof(gpu::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                vk::MemoryUse::Device, "frame uniforms");
    if (samples > f.samples) {
        f.samples_buffer = {};
        f.samples_buffer = vk::TexelBuffer::allocate(ctx_, uint64_t(samples) * 8,
                                                     gpu::texel_format(gpu::kBindingSamplesTexel),
                                                     "visibility samples", storage);
        f.samples = samples;
    }
    if (pixels > f.pixels) {
        // Tiles of kSkinTileSize pixels: never more than pixels.
        f.skin_tiles = vk::Buffer(ctx_, uint64_t(pixels) * 4, storage, vk::MemoryUse::Device,
                                  "skin depth tiles");
        f.pixel_buffer = vk::Buffer(ctx_, uint64_t(pixels) * sizeof(gpu::PixelOut), storage,
                                    vk::MemoryUse::Device, "pixels");
        f.pixels = pixels;
    }
    entries = std::max(entries, 1u);
    if (entries > f.entries || !f.requests.buffer.valid()) {
        f.requests = {};
        f.requests = vk::TexelBuffer::allocate(ctx_, uint64_t(entries) * 4, gpu::texel_format(gpu::kBindingRequestsTexel),
                                               "cache requests", storage);
        f.gather_list = vk::Buffer(ctx_, sizeof(gpu::GatherListHeader) + uint64_t(entries) * 4,
                                   storage,
                                   vk::MemoryUse::Device, "gather list");
        f.cache_values = {};
        f.cache_values = vk::TexelBuffer::allocate(ctx_, uint64_t(entries) * 16,
                                                   gpu::texel_format(gpu::kBindingCacheTexel), "cache values", storage);
        f.entries = entries;
    }
    // Reference mode's per-sample values; a one-texel stand-in otherwise (the resolve binds it).
    const uint32_t ref_samples = quality_.use_cache ? 1u : samples;
    if (ref_samples > f.reference_samples) {
        f.reference_values = {};
        f.reference_values = vk::TexelBuffer::allocate(ctx_, uint64_t(ref_samples) * 32,
                                                       gpu::texel_format(gpu::kBindingReferenceTexel),
                                                       "reference values", storage);
        f.reference_samples = ref_samples;
    }
    // Skin radiance per sample; a one-texel stand-in without skin (the resolve binds it).
    const uint32_t skin_samples = has_skin_ ? samples : 1u;
    if (skin_samples > f.skin_samples) {
        f.skin_values = {};
        f.skin_values = vk::TexelBuffer::allocate(ctx_, uint64_t(skin_samples) * 16,
                                                  gpu::texel_format(gpu::kBindingSkinTexel), "skin values",
                                                  storage);
        f.skin_list = vk::Buffer(ctx_, sizeof(gpu::GatherListHeader) + uint64_t(skin_samples) * 4, storage,
                                 vk::MemoryUse::Device, "skin sample list");
        f.skin_samples = skin_samples;
    }
    if (!f.counters.valid())
        f.counters = vk::Buffer(ctx_, sizeof(gpu::RenderCounters), storage, vk::MemoryUse::Device,
                                "render counters");
    if (!f.big_segments.valid()) // the hair points never change: one entry per point suffices
        f.big_segments = vk::Buffer(ctx_, big_segment_list_bytes(gpu_->hair().points.size()), storage,
                                    vk::MemoryUse::Device, "hair segments in pieces");
}

gpu::FrameUniforms Renderer::make_uniforms(const Camera& c, uint32_t diffuse_entries,
                                           uint32_t entries) const {
    const HairMaterial& m = material_;
    gpu::FrameUniforms u{};
    u.eye = c.eye;
    u.tan_half_fov = c.tan_half_fov;
    u.forward = c.forward;
    u.aspect = c.aspect;
    u.right = c.right;
    u.up = c.up;
    u.spp = quality_.spp;
    u.resolution = {c.width, c.height};
    u.strand_count = checked_u32(gpu_->hair().strand_count(), "strand count");
    u.point_count = checked_u32(gpu_->hair().points.size(), "point count");
    u.kd = m.kd;
    u.ks = m.ks;
    u.diffuse_th_min = m.diffuse_th_min;
    u.diffuse_th_max = m.diffuse_th_max;
    u.specular_half_width = m.specular_half_width;
    u.specular_shift = m.specular_shift;
    u.kk_exponent = m.kk_exponent;
    u.diffuse_rays = quality_.diffuse_rays;
    u.specular_rays = spec_[gpu::kSpecHasSpecular] ? quality_.specular_rays : 0u;
    u.skin_rays = quality_.skin_rays;
    // With the auto layer the density is its scale (lib/layer_density.glsl).
    u.density = spec_[gpu::kSpecDensityAuto] ? occlusion_.density_scale : occlusion_.density;
    u.cache_entries = entries;
    u.skin_albedo = skin_albedo_;
    u.diffuse_entries = diffuse_entries;
    u.environment = gpu_->environment().params();
    u.visibility_piece_samples = std::max(1u, quality_.visibility_piece_samples);
    if (near_field_) {
        u.near_height = occlusion_.near_distance;
        u.near_distance = occlusion_.near_distance * occlusion_.layer_thickness;
    }
    u.skin_ball_count = uint32_t(gpu_->skin_balls().size());
    std::copy(gpu_->skin_balls().begin(), gpu_->skin_balls().end(), u.skin_balls);
    u.skin_bound = gpu_->skin_bound().value_or(glm::vec4(0.0f, 0.0f, 0.0f, FLT_MAX));
    if (const OcclusionGrid* g = layer_grid_ ? gpu_->layer_grid() : nullptr; g && !g->empty()) {
        u.grid_origin = g->origin;
        u.grid_inv_voxel = 1.0f / g->voxel;
        u.grid_voxels = g->voxels;
        u.grid_ball = g->ball;
    }
    return u;
}

Frame Renderer::render(const CameraDesc& desc, int frame_number, const Progress& progress) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    CameraDesc local = desc; // relative to the scene origin, as the geometry is
    local.eye -= gpu_->origin();
    local.target -= gpu_->origin();
    const Camera camera = Camera::from(local);
    // Near plane: a millionth of the distance to the target keeps it scale-invariant.
    const float near_depth = 1e-6f * glm::length(desc.target - desc.eye);

    const HairArrays& hair = gpu_->hair();
    CachePlan plan;
    if (has_hair_ && quality_.use_cache) {
        CacheSettings cs = quality_.cache;
        cs.specular = spec_[gpu::kSpecHasSpecular] != 0;
        plan = plan_cache({hair.points, hair.strand_offsets}, camera, near_depth, cs, gpu_->tile_order());
    } else {
        plan.strands.assign(std::max<std::size_t>(hair.strand_count(), 1),
                            {gpu::kNoTile, gpu::kNoTile, 0u, 0u});
    }
    const uint32_t entries = plan.diffuse_entries + plan.specular_entries;
    const uint64_t samples64 = uint64_t(camera.width) * camera.height * quality_.spp;
    if (samples64 > 0xffffffffull)
        throw DeviceError("render: " + std::to_string(samples64) +
                          " samples are more than one frame can hold (2^32): lower the "
                          "resolution or the samples per pixel");
    const uint32_t samples = static_cast<uint32_t>(samples64);
    const uint32_t pixels = camera.width * camera.height;
    ensure_frame_buffers(samples, pixels, entries);
    PerFrame& f = *frame_;

    gpu::FrameUniforms u = make_uniforms(camera, plan.diffuse_entries, entries);
    u.near_depth = near_depth;
    u.sample_salt = quality_.random_rays_per_frame ? 0x5bd1e995u ^ uint32_t(frame_number) * 2654435761u : 0u;
    if (quality_.random_rays_per_frame && u.sample_salt == 0u) u.sample_salt = 1u;
    f.uniforms.upload(&u, sizeof(u));
    f.strand_cache = vk::TexelBuffer::create(ctx_, std::span<const gpu::StrandCacheTexel>(plan.strands),
                                             gpu::texel_format(gpu::kBindingStrandCache), "strand cache");
    f.entry_owner = vk::TexelBuffer::create(ctx_, std::span<const uint32_t>(plan.entry_owner),
                                            gpu::texel_format(gpu::kBindingEntryOwner), "cache entry owner");

    table_.set(gpu::kBindingFrame, f.uniforms);
    table_.set(gpu::kBindingStrandCache, f.strand_cache.view);
    table_.set(gpu::kBindingEntryOwner, f.entry_owner.view);
    table_.set(gpu::kBindingSamples, f.samples_buffer.buffer);
    table_.set(gpu::kBindingSamplesTexel, f.samples_buffer.view);
    table_.set(gpu::kBindingRequests, f.requests.buffer);
    table_.set(gpu::kBindingRequestsTexel, f.requests.view);
    table_.set(gpu::kBindingGatherList, f.gather_list);
    table_.set(gpu::kBindingCacheValues, f.cache_values.buffer);
    table_.set(gpu::kBindingCacheTexel, f.cache_values.view);
    table_.set(gpu::kBindingPixels, f.pixel_buffer);
    table_.set(gpu::kBindingCounters, f.counters);
    table_.set(gpu::kBindingSkinTiles, f.skin_tiles);
    table_.set(gpu::kBindingReferenceValues, f.reference_values.buffer);
    table_.set(gpu::kBindingReferenceTexel, f.reference_values.view);
    table_.set(gpu::kBindingSkinValues, f.skin_values.buffer);
    table_.set(gpu::kBindingSkinTexel, f.skin_values.view);
    table_.set(gpu::kBindingSkinList, f.skin_list);
    table_.set(gpu::kBindingBigSegments, f.big_segments);
    visibility_->bind(table_);
    if (request_) {
        request_->bind(table_);
        compact_->bind(table_);
        gather_->bind(table_);
    }
    if (reference_) reference_->bind(table_);
    if (skin_shade_) {
        skin_list_->bind(table_);
        skin_shade_->bind(table_);
    }
    resolve_->bind(table_);
    const auto t1 = clock::now();

    FrameShape shape{camera.width, camera.height, quality_.spp, u.point_count, entries};
    std::vector<vk::PassTiming> timings;
    uint32_t submissions = 0;
    auto run = [&](vk::CommandBatch& b) {
        b.submit_and_wait();
        ++submissions;
        for (const auto& t : b.timings()) {
            auto same = std::find_if(timings.begin(), timings.end(),
                                     [&](const vk::PassTiming& x) { return x.label == t.label; });
            if (same != timings.end()) same->milliseconds += t.milliseconds;
            else timings.push_back(t);
        }
    };
    auto report = [&](double fraction) {
        if (progress) progress(fraction);
    };
    // `items` in submissions of about quality_.submission_seconds each, progress from `from` to
    // `to`: the first of max(first_chunk, items / 16), each next one as many items as the rate
    // measured so far does in that time (at least kMinChunk, at most 8 times the last), in whole
    // workgroups, so lavapipe's loop budget (one per 8 invocations) covers the same invocations
    // however the work is split. Few submissions, since on lavapipe each dispatch costs about
    // 10 ms (it builds the shader anew with its uniforms inlined: docs/benchmarks.md) and idles
    // a core at its end; yet a progress step about every second, and no submission that runs
    // for minutes on a CPU. Each item's result depends on that item alone, so the split does
    // not change the image.
    const double submission_seconds = quality_.submission_seconds > 0.0 ? quality_.submission_seconds : 0.0;
    auto chunked = [&](const char* label, uint32_t items, uint32_t first_chunk, double from, double to,
                       const auto& record) {
        constexpr uint32_t kMinChunk = 4096;
        static_assert(kMinChunk % gpu::kRenderGroupSize == 0);
        auto whole_groups = [](double n) {
            const uint32_t g = gpu::kRenderGroupSize;
            return std::max(g, static_cast<uint32_t>(n) / g * g);
        };
        uint32_t chunk = whole_groups(std::max(double(first_chunk), double(items / 16)));
        double seconds = 0.0;
        for (uint32_t first = 0; first < items;) {
            const uint32_t n = std::min(chunk, items - first);
            const auto t = clock::now();
            vk::CommandBatch batch(ctx_, label);
            record(batch, first, n);
            run(batch);
            seconds += ms_since(t) * 1e-3;
            first += n;
            report(from + (to - from) * double(first) / double(items));
            const double per_second = double(first) / std::max(seconds, 1e-6);
            const double next = std::min(std::max(per_second * submission_seconds, double(kMinChunk)), 8.0 * chunk);
            chunk = whole_groups(std::min(next, double(items)));
        }
    };
    // A pass's rays in dispatches of `step` (kGatherRaysPerDispatch, render_layout.h: lavapipe's
    // loop limiter), record(first_ray, step) each; always one dispatch, which starts the running
    // sums and counts the items.
    auto for_ray_batches = [](uint32_t rays, uint32_t step, const auto& record_rays) {
        uint32_t r = 0;
        do {
            record_rays(r, step);
            r += step;
        } while (r < rays);
    };
    const uint32_t lobe_rays = std::max(quality_.diffuse_rays, quality_.specular_rays);
    static_assert(Quality{}.gather_rays_per_dispatch == gpu::kGatherRaysPerDispatch);
    const uint32_t per_dispatch = std::max(1u, quality_.gather_rays_per_dispatch);
    const uint32_t skin_rays = std::max(1u, quality_.skin_rays / quality_.spp); // per sample
    // Visibility and requests; then the gather in chunks of the list (the host learns its
    // length here), so long frames report progress; then skin shading; then the resolve.
    const bool gathers = request_ && entries > 0;
    {
        vk::CommandBatch batch(ctx_, "visibility");
        batch.fill(f.counters, 0u);
        visibility_->record(batch, shape, f.samples_buffer.buffer, f.big_segments);
        run(batch);
    }
    // Hair segments too large for one invocation, which the visibility pass listed.
    VisibilityPieces pieces;
    if (has_hair_) pieces = VisibilityPass::plan_pieces(f.big_segments, hair.points.size());
    if (pieces.pieces > 0) {
        vk::CommandBatch batch(ctx_, "visibility pieces");
        visibility_->record_pieces(batch, pieces.pieces);
        run(batch);
    }
    if (gathers || skin_list_) {
        vk::CommandBatch batch(ctx_, "requests");
        if (gathers) {
            batch.fill(f.requests.buffer, 0u);
            batch.fill(f.gather_list, 0u);
            request_->record(batch, shape);
            compact_->record(batch, shape);
        }
        if (skin_list_) {
            batch.fill(f.skin_list, 0u, 0, sizeof(gpu::GatherListHeader));
            skin_list_->record(batch, shape);
        }
        run(batch);
    }
    report(0.1);
    // Progress: visibility to 10%, the gathers to 90% (to 80% when skin shading follows).
    const double gathers_end = skin_shade_ ? 0.8 : 0.9;
    uint32_t requested = 0;
    if (gathers) {
        gpu::GatherListHeader header{};
        f.gather_list.download(&header, sizeof(header));
        requested = header.count;
        chunked("gather", requested, 16384, 0.1, gathers_end,
                [&](vk::CommandBatch& b, uint32_t first, uint32_t n) {
                    for_ray_batches(lobe_rays, per_dispatch,
                                    [&](uint32_t r, uint32_t k) { gather_->record(b, first, n, r, k); });
                });
    }
    if (reference_ && has_hair_) {
        chunked("reference gather", samples * 2, 65536, 0.1, gathers_end,
                [&](vk::CommandBatch& b, uint32_t first, uint32_t n) {
                    for_ray_batches(lobe_rays, per_dispatch,
                                    [&](uint32_t r, uint32_t k) { reference_->record(b, first, n, r, k); });
                });
    }
    uint32_t skin_listed = 0;
    if (skin_list_) {
        gpu::GatherListHeader header{};
        f.skin_list.download(&header, sizeof(header));
        skin_listed = header.count;
    }
    if (skin_shade_ && skin_listed > 0)
        chunked("skin shade", skin_listed, 65536, 0.8, 0.9,
                [&](vk::CommandBatch& b, uint32_t first, uint32_t n) {
                    for_ray_batches(skin_rays, gpu::kGatherRaysPerDispatch,
                                    [&](uint32_t r, uint32_t) { skin_shade_->record(b, first, n, r); });
                });
    {
        vk::CommandBatch batch(ctx_, "resolve");
        resolve_->record(batch, shape);
        run(batch);
    }
    report(1.0);

    Frame out;
    out.width = camera.width;
    out.height = camera.height;
    out.pixels.resize(pixels);
    f.pixel_buffer.download(out.pixels.data(), uint64_t(pixels) * sizeof(gpu::PixelOut));
    FrameStats& s = out.stats;
    s.passes = timings;
    f.counters.download(&s.counters, sizeof(s.counters));
    s.requested_entries = requested;
    s.segments_in_pieces = pieces.segments;
    s.visibility_pieces = pieces.pieces;
    s.submissions = submissions;
    // Passes count invocations whose loops lavapipe's loop limiter cut short (render_layout.h):
    // refuse such a frame rather than write a wrong image.
    if (s.counters.truncated_invocations != 0)
        throw DeviceError("render: " + std::to_string(s.counters.truncated_invocations) +
                          " shader invocations ran out of the device's loop budget (lavapipe "
                          "cuts every loop short after 65535 iterations per invocation) and would "
                          "give a wrong image: fewer samples per pixel or fewer rays would fit");
    // The resolve counts the samples it finished: on lavapipe (Mesa 22.3) reference gathers
    // inside its per-pixel sample loop used to lose invocations (the loop limiter above;
    // reference_gather.comp now runs them per sample). Refuse any frame that lost samples.
    if (s.counters.resolved_samples != samples)
        throw DeviceError("render: the resolve pass finished " +
                          std::to_string(s.counters.resolved_samples) + " of " +
                          std::to_string(samples) + " samples (the device dropped work)");
    s.strands = static_cast<uint32_t>(hair.strand_count());
    s.culled_strands = plan.culled_strands;
    s.diffuse_entries = plan.diffuse_entries;
    s.specular_entries = plan.specular_entries;
    s.peak_device_bytes = ctx_.peak_allocated_bytes();
    s.skin_pass = has_skin_;
    s.gather_pass = gathers;
    s.specular = spec_[gpu::kSpecHasSpecular] != 0;
    s.plan_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    s.wall_ms = ms_since(t0);
    return out;
}

} // namespace fg::render
