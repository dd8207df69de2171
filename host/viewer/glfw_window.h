#pragma once
// The viewer's window: GLFW initialised for Vulkan (no OpenGL context), one resizable window,
// and the instance extensions its surfaces need. Only `furgather view` includes this; the batch
// renderer never opens a display.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace fg::viewer {

class GlfwWindow {
public:
    // Throws fg::InputError (exit 2) with one line when there is no display, GLFW finds no
    // Vulkan loader, or the window cannot be created.
    GlfwWindow(uint32_t width, uint32_t height, const std::string& title);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return window_; }
    // What vkCreateInstance must enable for this window's surface (VK_KHR_surface, ..._xlib).
    static std::vector<const char*> required_instance_extensions();
    // glfwGetPhysicalDevicePresentationSupport: whether `family` can present to this display.
    static bool can_present(VkInstance instance, VkPhysicalDevice pd, uint32_t family);
    VkSurfaceKHR create_surface(VkInstance instance) const;

    // The framebuffer in pixels; 0 x 0 while minimized.
    void framebuffer_size(uint32_t& width, uint32_t& height) const;
    void set_title(const std::string& title) const;
    bool should_close() const;

private:
    GLFWwindow* window_ = nullptr;
};

} // namespace fg::viewer
