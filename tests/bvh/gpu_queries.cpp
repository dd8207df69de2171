#include "bvh/gpu_queries.h"

#include "bindings.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"
#include "vk/pipeline.h"
#include "vk/spirv_registry.h"

namespace fg::test {

gpu::BvhTestRay to_test_ray(const bvh::Ray& r, uint32_t ignore_strand) {
    return {r.origin, r.tmax, r.dir, 0u, glm::vec3(0.0f), ignore_strand};
}

namespace {

template <class Result>
std::vector<Result> run(vk::Context& ctx, const bvh::GpuBvh& bvh, const std::vector<gpu::BvhTestRay>& rays,
                        const char* program, bool hair) {
    std::vector<vk::Binding> bindings = {
        {gpu::kBvhTestBindingRays, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
        {gpu::kBvhTestBindingResults, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
        {hair ? gpu::kBindingHairNodes : gpu::kBindingSkinNodes, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
        {hair ? gpu::kBindingHairSegments : gpu::kBindingSkinTriangles, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}};
    if (hair) bindings.push_back({gpu::kBindingHairSegmentIds, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER});
    vk::ComputePipeline pipeline(ctx, {program, spirv_test::find(program), bindings, {}, sizeof(gpu::BvhTestPush)});
    vk::Buffer ray_buffer(ctx, rays.size() * sizeof(gpu::BvhTestRay), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                          vk::MemoryUse::Device, "test rays");
    ray_buffer.upload(std::span<const gpu::BvhTestRay>(rays));
    vk::Buffer results(ctx, rays.size() * sizeof(Result), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                       vk::MemoryUse::Device, "test results");
    vk::DescriptorSet set(ctx, pipeline);
    set.bind(gpu::kBvhTestBindingRays, ray_buffer).bind(gpu::kBvhTestBindingResults, results);
    if (hair) {
        set.bind(gpu::kBindingHairNodes, bvh.nodes)
            .bind(gpu::kBindingHairSegments, bvh.prims)
            .bind(gpu::kBindingHairSegmentIds, bvh.ids);
    } else {
        set.bind(gpu::kBindingSkinNodes, bvh.nodes).bind(gpu::kBindingSkinTriangles, bvh.prims);
    }
    vk::CommandBatch batch(ctx, program);
    const uint32_t n = static_cast<uint32_t>(rays.size());
    batch.dispatch(set, gpu::BvhTestPush{n}, vk::group_count(n, gpu::kBvhTestGroupSize));
    batch.submit_and_wait();
    return results.download_all<Result>();
}

} // namespace

std::vector<gpu::BvhTestSkinResult> run_skin_queries(vk::Context& ctx, const bvh::GpuBvh& bvh,
                                                     const std::vector<gpu::BvhTestRay>& rays) {
    return run<gpu::BvhTestSkinResult>(ctx, bvh, rays, "test_bvh_skin", false);
}

std::vector<gpu::BvhTestHairResult> run_hair_queries(vk::Context& ctx, const bvh::GpuBvh& bvh,
                                                     const std::vector<gpu::BvhTestRay>& rays) {
    return run<gpu::BvhTestHairResult>(ctx, bvh, rays, "test_bvh_hair", true);
}

} // namespace fg::test
