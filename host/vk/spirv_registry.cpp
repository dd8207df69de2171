#include "vk/spirv_registry.h"

#include "core/error.h"

#include <string>

namespace fg::spirv {

std::span<const uint32_t> find(std::string_view name, const Entry* entries, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        if (name == entries[i].name) return {entries[i].words, entries[i].word_count};
    throw DeviceError("no embedded SPIR-V program named '" + std::string(name) +
                      "' (is it listed in shaders/CMakeLists.txt?)");
}

} // namespace fg::spirv
