#include "vk/one_shot.h"

#include "core/error.h"
#include "vk/check.h"
#include "vk/context.h"

namespace fg::vk {

OneShot::OneShot(Context& ctx, const std::string& name) : ctx_(ctx), name_(name) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = ctx.command_pool();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    FG_VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &ai, &cmd_));
    ctx.set_name(VK_OBJECT_TYPE_COMMAND_BUFFER, reinterpret_cast<uint64_t>(cmd_), name);
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkResult r = vkCreateFence(ctx.device(), &fci, nullptr, &fence_);
    if (r != VK_SUCCESS) {
        vkFreeCommandBuffers(ctx.device(), ctx.command_pool(), 1, &cmd_);
        FG_VK_CHECK(r);
    }
    ctx.set_name(VK_OBJECT_TYPE_FENCE, reinterpret_cast<uint64_t>(fence_), name + " fence");
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    FG_VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));
}

OneShot::~OneShot() {
    // A recorded but never submitted (exception) buffer is simply freed; a submitted one has
    // been waited for, so nothing is in flight here.
    vkDestroyFence(ctx_.device(), fence_, nullptr);
    vkFreeCommandBuffers(ctx_.device(), ctx_.command_pool(), 1, &cmd_);
}

void OneShot::submit_and_wait(uint64_t timeout_ns) {
    if (submitted_) throw DeviceError("command buffer '" + name_ + "' submitted twice");
    submitted_ = true;
    FG_VK_CHECK(vkEndCommandBuffer(cmd_));
    ctx_.check_validation("'" + name_ + "' not submitted");
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd_;
    FG_VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, fence_));
    VkResult r = vkWaitForFences(ctx_.device(), 1, &fence_, VK_TRUE, timeout_ns);
    if (r == VK_TIMEOUT) {
        // Treated as a lost device: the caller reports it and exits (exit code 3).
        throw DeviceError("'" + name_ + "' did not finish within " +
                          std::to_string(timeout_ns / 1000000000ull) + " s");
    }
    FG_VK_CHECK(r);
}

} // namespace fg::vk
