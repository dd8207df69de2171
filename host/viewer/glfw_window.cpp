#include "viewer/glfw_window.h"

#include "core/error.h"
#include "vk/check.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace fg::viewer {
namespace {

std::string glfw_error() {
    const char* what = nullptr;
    glfwGetError(&what);
    return what ? what : "unknown GLFW error";
}

} // namespace

GlfwWindow::GlfwWindow(uint32_t width, uint32_t height, const std::string& title) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        throw InputError("view: no display (DISPLAY is not set); the viewer needs a window "
                         "system, 'furgather render' does not");
    if (!glfwInit()) throw InputError("view: cannot open the display: " + glfw_error());
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw InputError("view: GLFW finds no Vulkan loader with surface support for this display");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = glfw_error();
        glfwTerminate();
        throw InputError("view: cannot create a window: " + why);
    }
}

GlfwWindow::~GlfwWindow() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<const char*> GlfwWindow::required_instance_extensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names) throw InputError("view: GLFW knows no Vulkan surface extension for this display");
    return std::vector<const char*>(names, names + n);
}

bool GlfwWindow::can_present(VkInstance instance, VkPhysicalDevice pd, uint32_t family) {
    return glfwGetPhysicalDevicePresentationSupport(instance, pd, family) == GLFW_TRUE;
}

VkSurfaceKHR GlfwWindow::create_surface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    FG_VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

void GlfwWindow::framebuffer_size(uint32_t& width, uint32_t& height) const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    width = w > 0 ? uint32_t(w) : 0;
    height = h > 0 ? uint32_t(h) : 0;
}

void GlfwWindow::set_title(const std::string& title) const { glfwSetWindowTitle(window_, title.c_str()); }

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) != 0; }

} // namespace fg::viewer
