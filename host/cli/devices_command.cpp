#include "cli/devices_command.h"

#include "vk/context.h"

#include <cstdlib>

namespace fg::cli {

int devices_command(std::FILE* out) {
    const auto devices = vk::Context::list_devices();
    const char* env = std::getenv("FURGATHER_DEVICE");
    const uint32_t chosen = vk::select_device(devices, env ? env : "");
    for (const vk::DeviceInfo& d : devices) {
        const auto& l = d.limits;
        std::fprintf(out, "%s%u: %s\n", d.index == chosen ? "* " : "  ", d.index, d.name.c_str());
        std::fprintf(out, "     type %s, Vulkan %u.%u.%u, driver %s\n", vk::device_type_name(d.type),
                     VK_API_VERSION_MAJOR(d.api_version), VK_API_VERSION_MINOR(d.api_version),
                     VK_API_VERSION_PATCH(d.api_version), d.driver.c_str());
        std::fprintf(out, "     device-local memory %llu MiB, subgroup size %u\n",
                     static_cast<unsigned long long>(d.device_local_bytes >> 20), d.subgroup_size);
        std::fprintf(out, "     maxStorageBufferRange %u MiB, maxTexelBufferElements %u, "
                          "maxPushConstantsSize %u B\n",
                     l.maxStorageBufferRange >> 20, l.maxTexelBufferElements, l.maxPushConstantsSize);
        std::fprintf(out, "     maxComputeWorkGroupInvocations %u, maxComputeSharedMemorySize %u B, "
                          "timestampPeriod %.3g ns\n",
                     l.maxComputeWorkGroupInvocations, l.maxComputeSharedMemorySize,
                     static_cast<double>(l.timestampPeriod));
        if (!d.usable) std::fprintf(out, "     unusable: %s\n", d.unusable_reason.c_str());
    }
    std::fprintf(out, "(* = the device a plain run uses; override with --device NAME|INDEX or "
                      "FURGATHER_DEVICE)\n");
    return 0;
}

} // namespace fg::cli
