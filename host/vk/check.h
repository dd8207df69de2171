#pragma once
// Every VkResult is checked, in every build type: FG_VK_CHECK throws fg::DeviceError naming the
// call, the result and the source line. Never compiled out.
#include <vulkan/vulkan.h>

#include <string>

namespace fg::vk {

const char* result_name(VkResult r);
[[noreturn]] void throw_vk_error(VkResult r, const char* call, const char* file, int line);

} // namespace fg::vk

#define FG_VK_CHECK(call)                                                                          \
    do {                                                                                           \
        VkResult fg_vk_result_ = (call);                                                           \
        if (fg_vk_result_ != VK_SUCCESS)                                                           \
            ::fg::vk::throw_vk_error(fg_vk_result_, #call, __FILE__, __LINE__);                    \
    } while (0)
