#include "vk/context.h"

#include "core/error.h"
#include "vk/check.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

namespace fg::vk {
namespace {

std::atomic<uint64_t> g_validation_messages{0};

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

const char* kNoDeviceHelp =
    "no Vulkan device found: install Mesa's CPU driver lavapipe with "
    "'apt-get install mesa-vulkan-drivers' (or run tools/install-deps), or a GPU driver";

bool has_layer(const char* name) {
    uint32_t n = 0;
    FG_VK_CHECK(vkEnumerateInstanceLayerProperties(&n, nullptr));
    std::vector<VkLayerProperties> layers(n);
    FG_VK_CHECK(vkEnumerateInstanceLayerProperties(&n, layers.data()));
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool has_instance_extension(const char* name) {
    uint32_t n = 0;
    FG_VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr));
    std::vector<VkExtensionProperties> exts(n);
    FG_VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &n, exts.data()));
    return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

bool has_device_extension(VkPhysicalDevice pd, const char* name) {
    uint32_t n = 0;
    FG_VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr));
    std::vector<VkExtensionProperties> exts(n);
    FG_VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data()));
    return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

// vkCreateInstance, translating "no driver at all" into the installation hint.
VkInstance create_instance(const std::vector<const char*>& layers,
                           const std::vector<const char*>& extensions, const void* next) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "furgather";
    app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
    app.pEngineName = "furgather";
    app.apiVersion = VK_API_VERSION_1_2;
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pNext = next;
    ci.pApplicationInfo = &app;
    ci.enabledLayerCount = static_cast<uint32_t>(layers.size());
    ci.ppEnabledLayerNames = layers.data();
    ci.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    ci.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    VkResult r = vkCreateInstance(&ci, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
        throw DeviceError(kNoDeviceHelp, true);
    FG_VK_CHECK(r);
    return instance;
}

std::vector<VkPhysicalDevice> physical_devices(VkInstance instance) {
    uint32_t n = 0;
    FG_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
    std::vector<VkPhysicalDevice> devices(n);
    if (n) FG_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, devices.data()));
    return devices;
}

using QueueFilter = std::function<bool(VkInstance, VkPhysicalDevice, uint32_t)>;

int compute_queue_family(VkPhysicalDevice pd, VkInstance instance = VK_NULL_HANDLE,
                         const QueueFilter& filter = {}) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    // Prefer a family with compute but no graphics (async compute on GPUs), else any compute.
    int best = -1;
    for (uint32_t i = 0; i < n; ++i) {
        if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
        if (filter && !filter(instance, pd, i)) continue;
        if (best < 0 || !(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) best = static_cast<int>(i);
    }
    return best;
}

// The passes count with subgroupAdd and the gathers stop their ray loops with subgroupAny.
constexpr VkSubgroupFeatureFlags kSubgroupOperations =
    VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_VOTE_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;

DeviceInfo describe(VkPhysicalDevice pd, uint32_t index) {
    DeviceInfo info;
    info.index = index;
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    subgroup.pNext = &driver;
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &subgroup;
    vkGetPhysicalDeviceProperties2(pd, &props);
    info.name = props.properties.deviceName;
    info.type = props.properties.deviceType;
    info.api_version = props.properties.apiVersion;
    info.limits = props.properties.limits;
    info.subgroup_size = subgroup.subgroupSize;
    info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    VkPhysicalDeviceMemoryProperties mem{};
    vkGetPhysicalDeviceMemoryProperties(pd, &mem);
    for (uint32_t i = 0; i < mem.memoryHeapCount; ++i)
        if (mem.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            info.device_local_bytes += mem.memoryHeaps[i].size;

    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &f12;
    vkGetPhysicalDeviceFeatures2(pd, &features);
    if (VK_API_VERSION_MAJOR(info.api_version) == 1 && VK_API_VERSION_MINOR(info.api_version) < 2)
        info.unusable_reason = "needs Vulkan 1.2";
    else if (compute_queue_family(pd) < 0)
        info.unusable_reason = "has no compute queue";
    else if (!f12.scalarBlockLayout || !f12.hostQueryReset || !f12.shaderBufferInt64Atomics ||
             !features.features.shaderInt64)
        info.unusable_reason = "lacks scalarBlockLayout, hostQueryReset or 64-bit buffer atomics";
    else if (!(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
             (subgroup.supportedOperations & kSubgroupOperations) != kSubgroupOperations)
        info.unusable_reason = "lacks subgroup vote and arithmetic operations in compute shaders";
    info.usable = info.unusable_reason.empty();
    return info;
}

int type_rank(VkPhysicalDeviceType t) {
    switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
    }
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

} // namespace

const char* device_type_name(VkPhysicalDeviceType t) {
    switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
    }
}

uint64_t process_validation_message_count() { return g_validation_messages.load(); }

uint32_t select_device(const std::vector<DeviceInfo>& devices, const std::string& selector) {
    if (devices.empty()) throw DeviceError(kNoDeviceHelp, true);
    auto listing = [&] {
        std::string s;
        for (const DeviceInfo& d : devices)
            s += "\n  " + std::to_string(d.index) + ": " + d.name +
                 (d.usable ? "" : " (unusable: " + d.unusable_reason + ")");
        return s;
    };
    if (selector.empty()) {
        int best = -1;
        for (const DeviceInfo& d : devices)
            if (d.usable && (best < 0 || type_rank(d.type) > type_rank(devices[best].type)))
                best = static_cast<int>(d.index);
        if (best < 0) throw DeviceError("no usable Vulkan device:" + listing(), true);
        return static_cast<uint32_t>(best);
    }
    const bool numeric = std::all_of(selector.begin(), selector.end(),
                                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    for (const DeviceInfo& d : devices) {
        const bool match = numeric ? std::to_string(d.index) == selector
                                   : lower(d.name).find(lower(selector)) != std::string::npos;
        if (!match) continue;
        if (!d.usable)
            throw DeviceError("device '" + d.name + "' cannot run furgather: it " + d.unusable_reason);
        return d.index;
    }
    throw UsageError("no Vulkan device matches '" + selector + "'; the devices are:" + listing());
}

std::vector<DeviceInfo> Context::list_devices() {
    VkInstance instance = create_instance({}, {}, nullptr);
    std::vector<DeviceInfo> out;
    try {
        auto pds = physical_devices(instance);
        for (uint32_t i = 0; i < pds.size(); ++i) out.push_back(describe(pds[i], i));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return out;
}

Context::Context(const ContextOptions& options) : validation_(options.validation) {
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (validation_) {
        if (!has_layer(kValidationLayer))
            throw DeviceError("validation was requested but VK_LAYER_KHRONOS_validation is not "
                              "installed: 'apt-get install vulkan-validationlayers'");
        layers.push_back(kValidationLayer);
    }
    debug_utils_ = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debug_utils_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    for (const char* e : options.instance_extensions) {
        if (!has_instance_extension(e))
            throw DeviceError(std::string("the Vulkan loader does not offer ") + e, true);
        extensions.push_back(e);
    }
    if (validation_ && !debug_utils_)
        throw DeviceError("validation needs VK_EXT_debug_utils, which the loader does not offer");

    // Synchronization validation on top of the core checks: a missing barrier is a bug too.
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                      VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
    mci.pfnUserCallback = &Context::on_message;
    mci.pUserData = this;
    // The messenger in pNext also covers vkCreateInstance / vkDestroyInstance themselves.
    features.pNext = &mci;
    instance_ = create_instance(layers, extensions, validation_ ? &features : nullptr);

    try {
        if (validation_) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (!create) throw DeviceError("vkCreateDebugUtilsMessengerEXT is missing");
            FG_VK_CHECK(create(instance_, &mci, nullptr, &messenger_));
        }

        auto pds = physical_devices(instance_);
        std::vector<DeviceInfo> infos;
        for (uint32_t i = 0; i < pds.size(); ++i) infos.push_back(describe(pds[i], i));
        std::string selector = options.device_selector;
        if (selector.empty())
            if (const char* env = std::getenv("FURGATHER_DEVICE")) selector = env;
        const uint32_t chosen = select_device(infos, selector);
        physical_ = pds[chosen];
        info_ = infos[chosen];
        vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
        const int family = compute_queue_family(physical_, instance_, options.queue_family_filter);
        if (family < 0)
            throw DeviceError("device '" + info_.name + "' has no compute queue that can present "
                              "to this display", true);
        queue_family_ = static_cast<uint32_t>(family);
        for (const char* e : options.device_extensions)
            if (!has_device_extension(physical_, e))
                throw DeviceError("device '" + info_.name + "' lacks " + e, true);
        {
            uint32_t n = 0;
            vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, nullptr);
            std::vector<VkQueueFamilyProperties> families(n);
            vkGetPhysicalDeviceQueueFamilyProperties(physical_, &n, families.data());
            timestamp_valid_bits_ = families[queue_family_].timestampValidBits;
        }

        const float priority = 1.0f;
        VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        qci.queueFamilyIndex = queue_family_;
        qci.queueCount = 1;
        qci.pQueuePriorities = &priority;
        VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
        f12.scalarBlockLayout = VK_TRUE;
        f12.hostQueryReset = VK_TRUE;
        // 64-bit atomicMin resolves hair visibility (depth | primitive) order-independently.
        f12.shaderBufferInt64Atomics = VK_TRUE;
        VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
        features2.features.shaderInt64 = VK_TRUE;
        features2.pNext = &f12;
        VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        dci.pNext = &features2;
        dci.queueCreateInfoCount = 1;
        dci.pQueueCreateInfos = &qci;
        dci.enabledExtensionCount = static_cast<uint32_t>(options.device_extensions.size());
        dci.ppEnabledExtensionNames = options.device_extensions.data();
        FG_VK_CHECK(vkCreateDevice(physical_, &dci, nullptr, &device_));
        vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

        if (debug_utils_) {
            set_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
                vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
            begin_label_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
                vkGetInstanceProcAddr(instance_, "vkCmdBeginDebugUtilsLabelEXT"));
            end_label_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
                vkGetInstanceProcAddr(instance_, "vkCmdEndDebugUtilsLabelEXT"));
        }
        set_name(VK_OBJECT_TYPE_DEVICE, reinterpret_cast<uint64_t>(device_), "furgather device");
        set_name(VK_OBJECT_TYPE_QUEUE, reinterpret_cast<uint64_t>(queue_), "compute queue");

        VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pci.queueFamilyIndex = queue_family_;
        FG_VK_CHECK(vkCreateCommandPool(device_, &pci, nullptr, &command_pool_));
        set_name(VK_OBJECT_TYPE_COMMAND_POOL, reinterpret_cast<uint64_t>(command_pool_),
                 "compute command pool");
    } catch (...) {
        release();
        throw;
    }
    if (options.print_device)
        std::fprintf(stderr, "furgather: device %u: %s (%s, %s)\n", info_.index, info_.name.c_str(),
                     device_type_name(info_.type), info_.driver.c_str());
}

Context::~Context() { release(); }

void Context::release() {
    if (device_) {
        vkDeviceWaitIdle(device_); // result ignored: nothing left to do on failure here
        if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
    device_ = VK_NULL_HANDLE;
    command_pool_ = VK_NULL_HANDLE;
    messenger_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
}

void Context::set_name(VkObjectType type, uint64_t handle, const std::string& name) const {
    if (!set_name_ || !handle) return;
    VkDebugUtilsObjectNameInfoEXT ni{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    ni.objectType = type;
    ni.objectHandle = handle;
    ni.pObjectName = name.c_str();
    FG_VK_CHECK(set_name_(device_, &ni));
}

void Context::begin_label(VkCommandBuffer cmd, const char* label) const {
    if (!begin_label_) return;
    VkDebugUtilsLabelEXT l{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    l.pLabelName = label;
    begin_label_(cmd, &l);
}

void Context::end_label(VkCommandBuffer cmd) const {
    if (end_label_) end_label_(cmd);
}

uint64_t Context::validation_message_count() const {
    std::lock_guard lock(messages_mutex_);
    return messages_.size();
}

void Context::check_validation(const std::string& what) {
    std::lock_guard lock(messages_mutex_);
    if (messages_.size() == messages_checked_) return;
    const std::size_t first = messages_checked_, count = messages_.size() - first;
    messages_checked_ = messages_.size();
    throw DeviceError(what + ": stopped, the validation layer reported " + std::to_string(count) +
                      " message(s) since the last check, the first: " + messages_[first]);
}

std::vector<std::string> Context::validation_messages() const {
    std::lock_guard lock(messages_mutex_);
    return messages_;
}

void Context::track_allocation(int64_t delta) {
    allocated_ = static_cast<uint64_t>(static_cast<int64_t>(allocated_) + delta);
    peak_allocated_ = std::max(peak_allocated_, allocated_);
}

VkBool32 Context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                             VkDebugUtilsMessageTypeFlagsEXT,
                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<Context*>(user);
    const char* kind = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    std::string msg = std::string("validation ") + kind + ": " +
                      (data && data->pMessage ? data->pMessage : "(no message)");
    std::fprintf(stderr, "furgather: %s\n", msg.c_str());
    ++g_validation_messages;
    std::lock_guard lock(self->messages_mutex_);
    self->messages_.push_back(std::move(msg));
    return VK_FALSE;
}

} // namespace fg::vk
