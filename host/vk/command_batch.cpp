#include "vk/command_batch.h"

#include "core/error.h"
#include "vk/buffer.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/pipeline.h"

namespace fg::vk {

CommandBatch::CommandBatch(Context& ctx, const std::string& name, uint32_t max_timed_passes)
    : ctx_(ctx), cmd_(ctx, name) {
    if (ctx.timestamps_supported() && max_timed_passes > 0) {
        VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
        qi.queryCount = 2 * max_timed_passes;
        FG_VK_CHECK(vkCreateQueryPool(ctx.device(), &qi, nullptr, &queries_));
        ctx.set_name(VK_OBJECT_TYPE_QUERY_POOL, reinterpret_cast<uint64_t>(queries_),
                     name + " timestamps");
        vkResetQueryPool(ctx.device(), queries_, 0, qi.queryCount);
        max_timed_ = max_timed_passes;
    }
}

CommandBatch::~CommandBatch() {
    if (queries_) vkDestroyQueryPool(ctx_.device(), queries_, nullptr);
}

void CommandBatch::barrier() {
    VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    mb.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                       VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT |
                       VK_ACCESS_HOST_READ_BIT;
    constexpr VkPipelineStageFlags stages =
        VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    vkCmdPipelineBarrier(cmd_.buffer(), stages,
                         stages | VK_PIPELINE_STAGE_HOST_BIT,
                         0, 1, &mb, 0, nullptr, 0, nullptr);
}

VkCommandBuffer CommandBatch::prepare(const DescriptorSet& set, const void* push,
                                      uint32_t push_bytes) {
    const ComputePipeline& p = set.pipeline();
    if (!set.complete())
        throw DeviceError("pipeline '" + p.name() + "' dispatched with unbound descriptors");
    if (push_bytes != p.push_constant_bytes())
        throw DeviceError("pipeline '" + p.name() + "' expects " +
                          std::to_string(p.push_constant_bytes()) + " push-constant bytes, got " +
                          std::to_string(push_bytes));
    VkCommandBuffer cmd = cmd_.buffer();
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.handle());
    VkDescriptorSet ds = set.handle();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout(), 0, 1, &ds, 0, nullptr);
    if (push_bytes)
        vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes, push);
    return cmd;
}

void CommandBatch::close_span() {
    in_span_ = false;
    if (!span_open_) return;
    const auto end_query = static_cast<uint32_t>(2 * timings_.size() - 1);
    vkCmdWriteTimestamp(cmd_.buffer(), VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries_, end_query);
    span_open_ = false;
}

void CommandBatch::begin_pass(const char* label, const std::string& fallback) {
    const bool continues = label && in_span_ && timings_.back().label == label;
    if (!continues) close_span();
    ctx_.begin_label(cmd_.buffer(), label ? label : fallback.c_str());
    if (continues || !label) return;
    // Entry k is timed by queries 2k and 2k + 1 when the pool has them.
    if (queries_ && timings_.size() < max_timed_) {
        vkCmdWriteTimestamp(cmd_.buffer(), VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries_,
                            static_cast<uint32_t>(2 * timings_.size()));
        span_open_ = true;
    }
    timings_.push_back({label, 0.0});
    in_span_ = true;
}

void CommandBatch::end_pass() {
    ctx_.end_label(cmd_.buffer());
    barrier();
}

void CommandBatch::dispatch(const DescriptorSet& set, const void* push, uint32_t push_bytes,
                            uint32_t gx, uint32_t gy, uint32_t gz, const char* label) {
    const auto& lim = ctx_.info().limits;
    if (gx > lim.maxComputeWorkGroupCount[0] || gy > lim.maxComputeWorkGroupCount[1] ||
        gz > lim.maxComputeWorkGroupCount[2])
        throw DeviceError("pass '" + set.pipeline().name() +
                          "' needs more workgroups than the device allows");
    if (gx == 0 || gy == 0 || gz == 0) return; // nothing to do: the pass is skipped
    VkCommandBuffer cmd = prepare(set, push, push_bytes);
    begin_pass(label, set.pipeline().name());
    vkCmdDispatch(cmd, gx, gy, gz);
    end_pass();
}

void CommandBatch::fill(const Buffer& buffer, uint32_t value, VkDeviceSize offset, VkDeviceSize size) {
    close_span(); // a fill is no part of the pass before
    vkCmdFillBuffer(cmd_.buffer(), buffer.handle(), offset, size, value);
    barrier();
}

void CommandBatch::submit_and_wait() {
    close_span();
    cmd_.submit_and_wait();
    const uint32_t timed = std::min<uint32_t>(static_cast<uint32_t>(timings_.size()), max_timed_);
    if (!queries_ || timed == 0) return;
    std::vector<uint64_t> ticks(2 * timed);
    FG_VK_CHECK(vkGetQueryPoolResults(ctx_.device(), queries_, 0, 2 * timed,
                                      ticks.size() * sizeof(uint64_t), ticks.data(),
                                      sizeof(uint64_t),
                                      VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (uint32_t i = 0; i < timed; ++i)
        timings_[i].milliseconds =
            static_cast<double>(ticks[2 * i + 1] - ticks[2 * i]) * ctx_.timestamp_period_ns() * 1e-6;
}

} // namespace fg::vk
