#pragma once
// Shows an RGBA8 picture in the window: the pixels go into a host-visible staging buffer and a
// transfer copy puts them in the acquired swapchain image, which is then presented. One picture
// in flight: present() waits for its copy, so the staging buffer is free again on return.
#include "vk/buffer.h"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace fg::vk {
class Context;
}

namespace fg::viewer {

class Swapchain;

class Presenter {
public:
    Presenter(vk::Context& ctx, Swapchain& swapchain);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // `pixels`: extent.width * extent.height words in the swapchain's byte order, row 0 at the
    // top. False when the swapchain is out of date or suboptimal: recreate it and present again.
    bool present(const std::vector<uint32_t>& pixels);

private:
    vk::Context& ctx_;
    Swapchain& swapchain_;
    vk::Buffer staging_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence done_ = VK_NULL_HANDLE;
    VkSemaphore acquired_ = VK_NULL_HANDLE;
};

} // namespace fg::viewer
