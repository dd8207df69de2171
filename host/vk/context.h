#pragma once
// The Vulkan instance, the chosen physical device and its one compute queue. Headless: no
// surface, no window system. A real GPU is preferred, lavapipe is the fallback; the selector
// (--device NAME|INDEX, or FURGATHER_DEVICE) overrides both.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace fg::vk {

struct ContextOptions {
    // Empty: pick the best device. A decimal number: that index in `furgather devices`.
    // Anything else: the first device whose name contains it (case-insensitive).
    std::string device_selector;
    // Khronos validation with synchronization validation. Every message of warning or error
    // severity is printed and counted (validation_message_count()).
    bool validation = false;
    bool print_device = false; // one line on stderr naming the chosen device
    // For the viewer only (the batch renderer leaves these empty and stays headless): instance
    // extensions a window system needs (glfwGetRequiredInstanceExtensions), device extensions
    // (VK_KHR_swapchain), and a further condition on the queue family, e.g. "can present".
    // A device that has no such family or lacks an extension cannot be chosen: DeviceError
    // with no_device set (exit 2).
    std::vector<const char*> instance_extensions;
    std::vector<const char*> device_extensions;
    std::function<bool(VkInstance, VkPhysicalDevice, uint32_t family)> queue_family_filter;
};

struct DeviceInfo {
    uint32_t index = 0;
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t api_version = 0;
    std::string driver;
    VkPhysicalDeviceLimits limits{};
    uint32_t subgroup_size = 0;
    uint64_t device_local_bytes = 0;
    bool usable = false; // Vulkan 1.2, a compute queue, scalar block layout
    std::string unusable_reason;
};

const char* device_type_name(VkPhysicalDeviceType t);

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Every physical device with what furgather needs to know of it. Creates its own instance,
    // so it also works where no device is usable.
    static std::vector<DeviceInfo> list_devices();

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical_device() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return queue_family_; }
    VkCommandPool command_pool() const { return command_pool_; }
    const DeviceInfo& info() const { return info_; }
    const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }

    bool timestamps_supported() const { return timestamp_valid_bits_ != 0; }
    double timestamp_period_ns() const { return info_.limits.timestampPeriod; }
    bool is_cpu_device() const { return info_.type == VK_PHYSICAL_DEVICE_TYPE_CPU; }

    // Debug name on any object; a no-op where VK_EXT_debug_utils is absent.
    void set_name(VkObjectType type, uint64_t handle, const std::string& name) const;
    void begin_label(VkCommandBuffer cmd, const char* label) const;
    void end_label(VkCommandBuffer cmd) const;

    bool validation_enabled() const { return validation_; }
    uint64_t validation_message_count() const;
    std::vector<std::string> validation_messages() const;
    // After a pipeline's creation and before a submission: throws DeviceError naming `what` and
    // the first new message when the validation layer reported anything since the last check,
    // so invalid work is neither recorded with a bad pipeline nor submitted (a driver may crash
    // on it, as lavapipe does on a shader binding its layout lacks).
    void check_validation(const std::string& what);

    // Bytes currently allocated from device memory by this context (Buffer adds and removes).
    void track_allocation(int64_t delta);
    uint64_t allocated_bytes() const { return allocated_; }
    uint64_t peak_allocated_bytes() const { return peak_allocated_; }

private:
    void release(); // destroys whatever exists; safe on a half-built context
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT*,
                                                     void*);

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queue_family_ = 0;
    uint32_t timestamp_valid_bits_ = 0;
    VkCommandPool command_pool_ = VK_NULL_HANDLE;
    DeviceInfo info_;
    VkPhysicalDeviceMemoryProperties memory_{};
    bool validation_ = false;
    bool debug_utils_ = false;
    PFN_vkSetDebugUtilsObjectNameEXT set_name_ = nullptr;
    PFN_vkCmdBeginDebugUtilsLabelEXT begin_label_ = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT end_label_ = nullptr;

    mutable std::mutex messages_mutex_;
    std::vector<std::string> messages_;
    std::size_t messages_checked_ = 0; // messages_ seen by check_validation (under the mutex)
    uint64_t allocated_ = 0;
    uint64_t peak_allocated_ = 0;
};

// Validation messages counted over every Context of the process, including those reported while
// a context is destroyed (leaked objects).
uint64_t process_validation_message_count();

// The chosen device's index for a selector over `devices` (see ContextOptions); throws
// fg::DeviceError listing the devices when nothing matches.
uint32_t select_device(const std::vector<DeviceInfo>& devices, const std::string& selector);

} // namespace fg::vk
