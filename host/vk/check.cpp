#include "vk/check.h"

#include "core/error.h"

#include <cstring>

namespace fg::vk {

const char* result_name(VkResult r) {
    switch (r) {
#define FG_CASE(x)                                                                                 \
    case x:                                                                                        \
        return #x;
        FG_CASE(VK_SUCCESS)
        FG_CASE(VK_NOT_READY)
        FG_CASE(VK_TIMEOUT)
        FG_CASE(VK_INCOMPLETE)
        FG_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        FG_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        FG_CASE(VK_ERROR_INITIALIZATION_FAILED)
        FG_CASE(VK_ERROR_DEVICE_LOST)
        FG_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        FG_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        FG_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        FG_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        FG_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        FG_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        FG_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        FG_CASE(VK_ERROR_FRAGMENTED_POOL)
        FG_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        FG_CASE(VK_ERROR_INVALID_SHADER_NV)
        FG_CASE(VK_ERROR_UNKNOWN)
#undef FG_CASE
    default:
        return "VkResult(unknown)";
    }
}

void throw_vk_error(VkResult r, const char* call, const char* file, int line) {
    const char* base = std::strrchr(file, '/');
    std::string msg = std::string("Vulkan call failed: ") + call + " returned " + result_name(r) +
                      " (" + (base ? base + 1 : file) + ":" + std::to_string(line) + ")";
    if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
        msg += "; the scene needs more memory than the device offers: lower the resolution, the "
               "strand count or the cache densities";
    throw DeviceError(msg);
}

} // namespace fg::vk
