#pragma once
// A command buffer recorded once, submitted, and waited for (fence with a timeout: a device
// that never finishes becomes a DeviceError, not a hang).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace fg::vk {

class Context;

class OneShot {
public:
    OneShot(Context& ctx, const std::string& name);
    ~OneShot();
    OneShot(const OneShot&) = delete;
    OneShot& operator=(const OneShot&) = delete;

    VkCommandBuffer buffer() const { return cmd_; }
    // Ends recording, submits, waits. Throws fg::DeviceError on device loss or timeout.
    void submit_and_wait(uint64_t timeout_ns = kDefaultTimeoutNs);

    // Long enough for a film-resolution frame on a 2-core lavapipe, short of forever.
    static constexpr uint64_t kDefaultTimeoutNs = 3600ull * 1000000000ull;

private:
    Context& ctx_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    std::string name_;
    bool submitted_ = false;
};

} // namespace fg::vk
