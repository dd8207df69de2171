#include "render/gpu_scene.h"

#include "bindings.h"
#include "bvh/gpu_bvh.h"
#include "bvh/segment_bvh.h"
#include "bvh/triangle_bvh.h"
#include "core/error.h"
#include "core/ms_since.h"
#include "image/gpu_environment.h"
#include "render/fur_coverage.h"
#include "render/layer_calibration.h"
#include "render/occlusion_density.h"
#include "render/occlusion_grid.h"
#include "render/ray_cull.h"
#include "render/strand_order.h"
#include "render_layout.h"

#include "bvh/bounding_ball.h"
#include "bvh/interior_ball.h"
#include "core/finite.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <limits>

namespace fg::render {

namespace {

struct Bounds {
    glm::dvec3 lo, hi;
};

// The finite bounds of the hair's points and the skin's vertices; none without a finite one.
std::optional<Bounds> finite_bounds(const HairArrays& hair, const scene::Mesh* skin) {
    Bounds b{glm::dvec3(std::numeric_limits<double>::infinity()), glm::dvec3(-std::numeric_limits<double>::infinity())};
    auto grow = [&](const glm::vec3& p) {
        if (!finite(p)) return;
        b.lo = glm::min(b.lo, glm::dvec3(p));
        b.hi = glm::max(b.hi, glm::dvec3(p));
    };
    for (const glm::vec4& p : hair.points) grow(glm::vec3(p));
    if (skin)
        for (const glm::vec3& p : skin->positions) grow(p);
    if (!(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z)) return std::nullopt;
    return b;
}

glm::vec3 centre_of(const std::optional<Bounds>& b) { return b ? glm::vec3(0.5 * (b->lo + b->hi)) : glm::vec3(0.0f); }

// Where gather rays can start: the box around the hair and the skin as the device traces them
// (shifted, in float), grown by a thousandth for the rays' offsets off the surfaces.
Bounds ray_origins(const Bounds& shifted) {
    const glm::dvec3 lo = shifted.lo, hi = shifted.hi;
    const glm::dvec3 pad = 1e-3 * (hi - lo) + 1e-6 * glm::max(glm::abs(lo), glm::abs(hi));
    return {lo - pad, hi + pad};
}

// The balls inside the closed parts of the skin, the largest kMaxSkinBalls, for rays from
// `origins` (ray_origins).
std::vector<glm::vec4> inner_balls(const scene::Mesh& skin, const std::vector<uint32_t>& parts,
                                   const Bounds& origins) {
    std::vector<glm::vec4> balls;
    uint32_t first = 0;
    for (uint32_t count : parts) {
        if (const auto b = bvh::interior_ball(skin, {first, count}, origins.lo, origins.hi)) balls.push_back(*b);
        first += count;
    }
    std::sort(balls.begin(), balls.end(), [](const glm::vec4& a, const glm::vec4& b) { return a.w > b.w; });
    if (balls.size() > gpu::kMaxSkinBalls) balls.resize(gpu::kMaxSkinBalls);
    return balls;
}

} // namespace

glm::vec3 render_origin(const HairArrays& hair, const scene::Mesh* skin) { return centre_of(finite_bounds(hair, skin)); }

void shift_by(HairArrays& hair, scene::Mesh* skin, const glm::vec3& origin) {
    for (glm::vec4& p : hair.points) p -= glm::vec4(origin, 0.0f);
    if (skin)
        for (glm::vec3& p : skin->positions) p -= origin;
}

GpuScene::GpuScene(vk::Context& ctx, const RenderScene& scene)
    : ctx_(ctx), pipelines_(ctx, default_pipeline_cache_file(ctx)) {
    const auto t_start = std::chrono::steady_clock::now();
    if (!scene.environment) throw InputError("render: the scene has no environment");
    if (!scene.hair) throw InputError("render: the scene has no hair arrays");
    hair_ = scene.hair;
    skin_ = scene.skin;
    // Float positions far from the origin carry absolute errors of their own magnitude's ulps,
    // and offset_ray_origin moves rays 256 of those ulps off the skin: at 1e5 that is 2 units,
    // more than a furball's fur. Rendering relative to the centre of the scene's bounds keeps
    // every position as precise as the scene's size allows, wherever it sits in the world; the
    // camera moves with it (Renderer::render).
    const std::optional<Bounds> bounds = finite_bounds(*hair_, skin_);
    origin_ = centre_of(bounds);
    if (origin_ != glm::vec3(0.0f)) {
        local_hair_ = std::make_unique<HairArrays>(*hair_);
        if (skin_) local_skin_ = std::make_unique<scene::Mesh>(*skin_);
        shift_by(*local_hair_, local_skin_.get(), origin_);
        hair_ = local_hair_.get();
        if (skin_) skin_ = local_skin_.get();
    }
    has_skin_ = skin_ && !skin_->triangles.empty();
    has_hair_ = hair_->strand_count() > 0;
    // The shifted box: rounding is monotone, so the shifted extremes are the extremes shifted.
    if (has_skin_ && bounds) {
        const Bounds origins = ray_origins(
            {glm::dvec3(glm::vec3(bounds->lo) - origin_), glm::dvec3(glm::vec3(bounds->hi) - origin_)});
        skin_balls_ = inner_balls(*skin_, scene.skin_parts, origins);
        if (scene.bound_skin) skin_bound_ = bvh::bounding_ball(*skin_, origins.lo, origins.hi);
    }

    tile_order_ = spatial_strand_order({hair_->points, hair_->strand_offsets});
    hair_texels_ = upload_hair(ctx, *hair_);
    // Every pass that can trace declares both BVHs; a scene without one binds a stand-in.
    dummy_rgba_ = vk::TexelBuffer::create(ctx, nullptr, 0, gpu::texel_format(gpu::kBindingSkinTriangles),
                                          "no BVH");
    dummy_rg_ = vk::TexelBuffer::create(ctx, nullptr, 0, gpu::texel_format(gpu::kBindingHairSegmentIds),
                                        "no BVH ids");
    dummy_rg32f_ = vk::TexelBuffer::create(ctx, nullptr, 0, gpu::texel_format(gpu::kBindingLayerCalibration),
                                           "no layer calibration");
    dummy_rgba32ui_ = vk::TexelBuffer::create(ctx, nullptr, 0, gpu::texel_format(gpu::kBindingRayCull),
                                              "no BVH nodes, ray cull masks or layer voxels");
    dummy_r32ui_ = vk::TexelBuffer::create(ctx, nullptr, 0, gpu::texel_format(gpu::kBindingLayerBricks),
                                           "no layer grid");
    const auto t_skin = std::chrono::steady_clock::now();
    if (has_skin_) {
        skin_host_bvh_ = std::make_unique<bvh::Bvh>(bvh::build_triangle_bvh(*skin_));
        skin_bvh_ = std::make_unique<bvh::GpuBvh>(
            bvh::upload_skin_bvh(ctx, *skin_host_bvh_, *skin_, "skin BVH"));
        // Skin under no strand is bare: the volumetric layer dims skin by its coverage.
        std::vector<glm::vec3> roots;
        roots.reserve(hair_->strand_count());
        for (const glm::uvec4& s : hair_->strands) roots.emplace_back(hair_->points[s.x]);
        const FurCoverage coverage = fur_coverage(*skin_, roots);
        skin_normals_ = upload_skin_normals(ctx, *skin_, coverage.vertex);
    }
    times_.skin_ms = ms_since(t_skin);
    environment_ = std::make_unique<image::GpuEnvironment>(ctx, *scene.environment);
    times_.construct_ms = ms_since(t_start);
}

GpuScene::~GpuScene() = default;

const scene::Groom& GpuScene::hair_groom() {
    if (!hair_groom_) hair_groom_ = std::make_unique<scene::Groom>(groom_of(*hair_));
    return *hair_groom_;
}

const bvh::Bvh& GpuScene::calibration_hair_bvh() {
    if (hair_host_bvh_) return *hair_host_bvh_;
    if (!hair_calibration_bvh_)
        hair_calibration_bvh_ = std::make_unique<bvh::Bvh>(
            bvh::build_segment_bvh(hair_groom(), bvh::segment_build_options(), kCalibrationSegmentsPerBox));
    return *hair_calibration_bvh_;
}

const bvh::Bvh& GpuScene::host_hair_bvh() {
    if (!hair_host_bvh_) {
        hair_host_bvh_ = std::make_unique<bvh::Bvh>(bvh::build_segment_bvh(hair_groom()));
        hair_calibration_bvh_.reset(); // later calibrations trace this one
    }
    return *hair_host_bvh_;
}

void GpuScene::ensure_hair_bvh() {
    if (hair_bvh_ || !has_hair_) return;
    const auto t0 = std::chrono::steady_clock::now();
    const bvh::Bvh& bvh = host_hair_bvh();
    hair_bvh_ = std::make_unique<bvh::GpuBvh>(bvh::upload_hair_bvh(ctx_, bvh, hair_groom(), "hair BVH"));
    times_.hair_bvh_ms += ms_since(t0);
}

void GpuScene::ensure_ray_cull() {
    if (ray_cull_.view.handle() != VK_NULL_HANDLE) return;
    if (!can_cull_rays()) return;
    const auto t0 = std::chrono::steady_clock::now();
    ray_cull_ = upload_ray_cull(ctx_, skin_cull_masks(*hair_, *skin_));
    times_.ray_cull_ms += ms_since(t0);
}

void GpuScene::ensure_auto_layer(float near_height, float near_distance, bool grid, float layer_thickness) {
    if (layer_calibrations_.count({grid, near_height})) return;
    const auto t0 = std::chrono::steady_clock::now();
    const scene::Mesh* skin = has_skin_ ? skin_ : nullptr;
    // The calibration's hair BVH is built beside the bake: neither reads the other, and the
    // build's serial top levels leave a core to the bake's threads.
    std::future<double> hair_bvh_ms = std::async(std::launch::async, [this] {
        const auto t_bvh = std::chrono::steady_clock::now();
        calibration_hair_bvh(); // builds the groom too
        return ms_since(t_bvh);
    });
    if (grid && !layer_grid_) {
        layer_grid_ = std::make_unique<OcclusionGrid>(bake_occlusion_grid(*hair_, skin, layer_thickness));
        const OcclusionGrid& g = *layer_grid_;
        if (!g.empty()) {
            layer_bricks_ = vk::TexelBuffer::create(ctx_, std::span<const uint32_t>(g.brick_index),
                                                    gpu::texel_format(gpu::kBindingLayerBricks), "layer bricks");
            layer_voxels_ = vk::TexelBuffer::create(ctx_, std::span<const glm::uvec4>(g.texels),
                                                    gpu::texel_format(gpu::kBindingLayerVoxels), "layer voxels");
        }
    }
    if (!grid && !layer_density_) {
        layer_density_ = std::make_unique<OcclusionDensity>(bake_occlusion_density(*hair_, skin));
        const OcclusionDensity& d = *layer_density_;
        strand_layer_ = vk::TexelBuffer::create(ctx_, std::span<const glm::vec4>(d.strand_texels),
                                                gpu::texel_format(gpu::kBindingStrandLayer), "strand layer");
        if (skin)
            skin_layer_ = vk::TexelBuffer::create(ctx_, std::span<const glm::vec4>(d.skin_texels),
                                                  gpu::texel_format(gpu::kBindingSkinLayer), "skin layer");
    }
    const double bvh_ms = hair_bvh_ms.get();
    const bvh::Bvh& hair_bvh = calibration_hair_bvh();
    CalibrationOptions options;
    options.near_height = near_height;
    options.near_distance = near_distance;
    const CalibratedLayer layer = grid ? CalibratedLayer(*layer_grid_) : CalibratedLayer(*layer_density_);
    const LayerCalibration cal =
        calibrate_layer(*hair_, hair_groom(), hair_bvh, layer, skin, skin ? skin_host_bvh_.get() : nullptr, options);
    const std::vector<glm::vec2> cal_texels = cal.texels();
    layer_calibrations_[{grid, near_height}] = vk::TexelBuffer::create(ctx_, std::span<const glm::vec2>(cal_texels),
                                                 gpu::texel_format(gpu::kBindingLayerCalibration),
                                                 "layer calibration");
    times_.auto_layer_ms += ms_since(t0);
    if (std::getenv("FURGATHER_LAYER_DEBUG")) {
        if (grid)
            std::fprintf(stderr, "auto layer (grid): voxel %.4g, %u x %u x %u voxels, %zu bricks kept, bake %.2f s; ",
                         layer_grid_->voxel, layer_grid_->voxels.x, layer_grid_->voxels.y, layer_grid_->voxels.z,
                         layer_grid_->texels.size() / (gpu::kLayerBrickSide * gpu::kLayerBrickSide * gpu::kLayerBrickSide),
                         layer_grid_->seconds);
        else
            std::fprintf(stderr, "auto layer (column): R %.4g, median column l d per area %.4g, bake %.2f s; ",
                         layer_density_->radius, layer_density_->median_depth, layer_density_->seconds);
        std::fprintf(stderr, "host hair BVH %.0f ms; calibration %llu rays, %.2f s (points %.2f s); Omega (rows: "
                             "height, columns: mu -1..1):\n",
                     bvh_ms, (unsigned long long)cal.traced, cal.seconds, cal.points_seconds);
        for (uint32_t k = 0; k < gpu::kCalibrationHeights; ++k) {
            for (uint32_t j = 0; j < gpu::kCalibrationCosines; ++j)
                std::fprintf(stderr, " %5.2f(%u)", cal.omega[k * gpu::kCalibrationCosines + j],
                             cal.rays[k * gpu::kCalibrationCosines + j]);
            std::fprintf(stderr, "\n");
        }
    }
}

void GpuScene::bind(ResourceTable& table, bool raytraced, bool auto_layer, bool ray_cull,
                    float near_height, bool grid) const {
    for (const BoundTexels& t : hair_texels_) table.set(t.binding, t.texels.view);
    for (uint32_t b : {gpu::kBindingSkinTriangles, gpu::kBindingSkinNormals, gpu::kBindingHairSegments,
                       gpu::kBindingStrandLayer, gpu::kBindingSkinLayer})
        table.set(b, dummy_rgba_.view);
    for (uint32_t b : {gpu::kBindingSkinNodes, gpu::kBindingHairNodes}) table.set(b, dummy_rgba32ui_.view);
    table.set(gpu::kBindingHairSegmentIds, dummy_rg_.view);
    table.set(gpu::kBindingLayerCalibration, dummy_rg32f_.view);
    table.set(gpu::kBindingLayerBricks, dummy_r32ui_.view);
    table.set(gpu::kBindingLayerVoxels, dummy_rgba32ui_.view);
    table.set(gpu::kBindingRayCull, ray_cull && ray_cull_.view.handle() != VK_NULL_HANDLE
                                        ? ray_cull_.view
                                        : dummy_rgba32ui_.view);
    const auto cal = layer_calibrations_.find({grid, near_height});
    if (auto_layer && cal != layer_calibrations_.end()) {
        if (grid && layer_voxels_.view.handle() != VK_NULL_HANDLE) {
            table.set(gpu::kBindingLayerBricks, layer_bricks_.view);
            table.set(gpu::kBindingLayerVoxels, layer_voxels_.view);
        }
        if (!grid) table.set(gpu::kBindingStrandLayer, strand_layer_.view);
        if (!grid && skin_layer_.view.handle() != VK_NULL_HANDLE) table.set(gpu::kBindingSkinLayer, skin_layer_.view);
        table.set(gpu::kBindingLayerCalibration, cal->second.view);
    }
    if (skin_bvh_) {
        table.set(gpu::kBindingSkinNodes, skin_bvh_->nodes);
        table.set(gpu::kBindingSkinTriangles, skin_bvh_->prims);
        table.set(gpu::kBindingSkinNormals, skin_normals_.view);
    }
    if (raytraced && hair_bvh_) {
        table.set(gpu::kBindingHairNodes, hair_bvh_->nodes);
        table.set(gpu::kBindingHairSegments, hair_bvh_->prims);
        table.set(gpu::kBindingHairSegmentIds, hair_bvh_->ids);
    }
    table.set(gpu::kBindingEnvironmentMap, environment_->map());
}

} // namespace fg::render
