#include "viewer/swapchain.h"

#include "core/error.h"
#include "vk/check.h"
#include "vk/context.h"

#include <algorithm>

namespace fg::viewer {

Swapchain::Swapchain(vk::Context& ctx, VkSurfaceKHR surface) : ctx_(ctx), surface_(surface) {
    try {
        VkBool32 supported = VK_FALSE;
        FG_VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical_device(), ctx.queue_family(),
                                                         surface_, &supported));
        if (!supported)
            throw DeviceError("view: device '" + ctx.info().name +
                              "' cannot present to this window's surface", true);
        uint32_t n = 0;
        FG_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface_, &n, nullptr));
        std::vector<VkSurfaceFormatKHR> formats(n);
        if (n)
            FG_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), surface_, &n,
                                                             formats.data()));
        const VkFormat wanted[] = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM,
                                   VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB};
        bool found = false;
        for (VkFormat w : wanted) {
            for (const VkSurfaceFormatKHR& f : formats)
                if (!found && f.format == w && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                    format_ = f;
                    found = true;
                }
        }
        if (!found)
            throw DeviceError("view: the window's surface offers no 8-bit RGBA or BGRA format", true);
        bgra_ = format_.format == VK_FORMAT_B8G8R8A8_UNORM || format_.format == VK_FORMAT_B8G8R8A8_SRGB;
    } catch (...) {
        vkDestroySurfaceKHR(ctx_.instance(), surface_, nullptr);
        throw;
    }
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(ctx_.device()); // result ignored: a destructor has nothing left to do
    destroy_images();
    if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
    vkDestroySurfaceKHR(ctx_.instance(), surface_, nullptr);
}

void Swapchain::destroy_images() {
    for (VkSemaphore s : copied_) vkDestroySemaphore(ctx_.device(), s, nullptr);
    copied_.clear();
    images_.clear();
}

bool Swapchain::recreate(uint32_t width, uint32_t height) {
    FG_VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
    VkSurfaceCapabilitiesKHR caps{};
    FG_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical_device(), surface_, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw DeviceError("view: the window's swapchain images cannot be written by copies "
                          "(no TRANSFER_DST usage)", true);
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) { // the surface takes the swapchain's size
        extent.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    destroy_images();
    if (extent.width == 0 || extent.height == 0 || width == 0 || height == 0) {
        if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
        swapchain_ = VK_NULL_HANDLE;
        return false;
    }
    uint32_t count = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
    VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    for (VkCompositeAlphaFlagBitsKHR a :
         {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
          VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (caps.supportedCompositeAlpha & a) {
            alpha = a;
            break;
        }

    VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    ci.surface = surface_;
    ci.minImageCount = count;
    ci.imageFormat = format_.format;
    ci.imageColorSpace = format_.colorSpace;
    ci.imageExtent = extent;
    ci.imageArrayLayers = 1;
    ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.preTransform = caps.currentTransform;
    ci.compositeAlpha = alpha;
    ci.presentMode = VK_PRESENT_MODE_FIFO_KHR; // the one mode every implementation has
    ci.clipped = VK_TRUE;
    ci.oldSwapchain = swapchain_;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    const VkResult r = vkCreateSwapchainKHR(ctx_.device(), &ci, nullptr, &created);
    if (swapchain_) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
    FG_VK_CHECK(r);
    swapchain_ = created;
    extent_ = extent;

    uint32_t n = 0;
    FG_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, nullptr));
    images_.resize(n);
    FG_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, images_.data()));
    for (uint32_t i = 0; i < n; ++i) {
        VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore s = VK_NULL_HANDLE;
        FG_VK_CHECK(vkCreateSemaphore(ctx_.device(), &si, nullptr, &s));
        copied_.push_back(s);
    }
    return true;
}

} // namespace fg::viewer
