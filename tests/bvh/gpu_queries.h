#pragma once
// Runs the BVH test programs (shaders/tests/bvh_skin.comp, bvh_hair.comp) on a batch of rays.
#include "bvh/gpu_bvh.h"
#include "bvh/ray.h"
#include "bvh_test_layout.h"
#include "vk/context.h"

#include <vector>

namespace fg::test {

gpu::BvhTestRay to_test_ray(const bvh::Ray& r, uint32_t ignore_strand = gpu::kBvhNoHit);

std::vector<gpu::BvhTestSkinResult> run_skin_queries(vk::Context& ctx, const bvh::GpuBvh& bvh,
                                                     const std::vector<gpu::BvhTestRay>& rays);
std::vector<gpu::BvhTestHairResult> run_hair_queries(vk::Context& ctx, const bvh::GpuBvh& bvh,
                                                     const std::vector<gpu::BvhTestRay>& rays);

} // namespace fg::test
