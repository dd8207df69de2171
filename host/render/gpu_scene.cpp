#include "render/gpu_scene.h"

#include "bindings.h"
#include "bvh/gpu_bvh.h"
#include "bvh/segment_bvh.h"
#include "bvh/triangle_bvh.h"
#include "core/error.h"
#include "image/gpu_environment.h"
#include "render/fur_coverage.h"

#include <cmath>
#include <limits>

namespace fg::render {

GpuScene::GpuScene(vk::Context& ctx, const RenderScene& scene) : ctx_(ctx), pipelines_(ctx) {
    if (!scene.environment) throw InputError("render: the scene has no environment");
    if (!scene.hair) throw InputError("render: the scene has no hair arrays");
    hair_ = scene.hair;
    skin_ = scene.skin;
    // Float positions far from the origin carry absolute errors of their own magnitude's ulps,
    // and offset_ray_origin moves rays 256 of those ulps off the skin: at 1e5 that is 2 units,
    // more than a furball's fur. Rendering relative to the centre of the scene's bounds keeps
    // every position as precise as the scene's size allows, wherever it sits in the world; the
    // camera moves with it (Renderer::render).
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    auto grow = [&](glm::vec3 p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    };
    for (const glm::vec4& p : hair_->points) grow(glm::vec3(p));
    if (skin_)
        for (const glm::vec3& p : skin_->positions) grow(p);
    if (lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z) origin_ = glm::vec3(0.5 * (lo + hi));
    if (origin_ != glm::vec3(0.0f)) {
        local_hair_ = std::make_unique<HairArrays>(*hair_);
        for (glm::vec4& p : local_hair_->points) p -= glm::vec4(origin_, 0.0f);
        hair_ = local_hair_.get();
        if (skin_) {
            local_skin_ = std::make_unique<scene::Mesh>(*skin_);
            for (glm::vec3& p : local_skin_->positions) p -= origin_;
            skin_ = local_skin_.get();
        }
    }
    has_skin_ = skin_ && !skin_->triangles.empty();
    has_hair_ = hair_->strand_count() > 0;

    hair_texels_ = upload_hair(ctx, *hair_);
    // Every pass that can trace declares both BVHs; a scene without one binds a stand-in.
    dummy_rgba_ = vk::TexelBuffer::create(ctx, nullptr, 0, gpu::texel_format(gpu::kBindingSkinNodes),
                                          "no BVH");
    dummy_rg_ = vk::TexelBuffer::create(ctx, nullptr, 0, gpu::texel_format(gpu::kBindingHairSegmentIds),
                                        "no BVH ids");
    if (has_skin_) {
        skin_bvh_ = std::make_unique<bvh::GpuBvh>(
            bvh::upload_skin_bvh(ctx, bvh::build_triangle_bvh(*skin_), *skin_, "skin BVH"));
        // Skin under no strand is bare: the volumetric layer dims skin by its coverage.
        std::vector<glm::vec3> roots;
        roots.reserve(hair_->strand_count());
        for (const glm::uvec4& s : hair_->strands) roots.emplace_back(hair_->points[s.x]);
        const FurCoverage coverage = fur_coverage(*skin_, roots);
        skin_normals_ = upload_skin_normals(ctx, *skin_, coverage.vertex);
    }
    environment_ = std::make_unique<image::GpuEnvironment>(ctx, *scene.environment);
}

GpuScene::~GpuScene() = default;

void GpuScene::ensure_hair_bvh() {
    if (hair_bvh_ || !has_hair_) return;
    const scene::Groom groom = groom_of(*hair_);
    hair_bvh_ = std::make_unique<bvh::GpuBvh>(
        bvh::upload_hair_bvh(ctx_, bvh::build_segment_bvh(groom), groom, "hair BVH"));
}

void GpuScene::bind(ResourceTable& table, bool raytraced) const {
    for (const BoundTexels& t : hair_texels_) table.set(t.binding, t.texels.view);
    for (uint32_t b : {gpu::kBindingSkinNodes, gpu::kBindingSkinTriangles, gpu::kBindingSkinNormals,
                       gpu::kBindingHairNodes, gpu::kBindingHairSegments})
        table.set(b, dummy_rgba_.view);
    table.set(gpu::kBindingHairSegmentIds, dummy_rg_.view);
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
