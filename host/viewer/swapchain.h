#pragma once
// The window's surface and swapchain on the context's queue. Images are written by transfer
// copies only (the viewer draws nothing itself), so the swapchain needs TRANSFER_DST usage and
// an 8-bit RGBA or BGRA format; the bytes copied in are already sRGB-encoded, which both the
// UNORM and the SRGB formats show unchanged (a copy does no colour conversion).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace fg::vk {
class Context;
}

namespace fg::viewer {

class Swapchain {
public:
    // Takes ownership of `surface`. Throws fg::DeviceError (no_device: exit 2) when the
    // context's queue cannot present to it or no usable format or usage is offered.
    Swapchain(vk::Context& ctx, VkSurfaceKHR surface);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // (Re)creates the swapchain for a framebuffer of width x height, after the device is idle.
    // Returns false, with no swapchain, when the surface's extent is 0 (a minimized window).
    bool recreate(uint32_t width, uint32_t height);
    bool valid() const { return swapchain_ != VK_NULL_HANDLE; }

    VkSwapchainKHR handle() const { return swapchain_; }
    VkExtent2D extent() const { return extent_; }
    bool bgra() const { return bgra_; } // images store B, G, R, A in byte order
    VkImage image(uint32_t i) const { return images_[i]; }
    // Signalled by the copy into image i, waited on by its presentation: one per image, so a
    // semaphore is reused only once its image was presented and acquired again.
    VkSemaphore copied(uint32_t i) const { return copied_[i]; }

private:
    void destroy_images();

    vk::Context& ctx_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format_{};
    bool bgra_ = false;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<VkSemaphore> copied_;
};

} // namespace fg::viewer
