#include "vk/spirv_registry.h"

#include "core/error.h"

#include <map>
#include <stdexcept>
#include <string>

namespace fg::spirv {
namespace {

std::map<std::string, std::span<const uint32_t>, std::less<>>& substitutions() {
    static std::map<std::string, std::span<const uint32_t>, std::less<>> s;
    return s;
}

} // namespace

std::span<const uint32_t> find(std::string_view name, const Entry* entries, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        if (name == entries[i].name) return {entries[i].words, entries[i].word_count};
    throw DeviceError("no embedded SPIR-V program named '" + std::string(name) +
                      "' (is it listed in shaders/CMakeLists.txt?)");
}

std::span<const uint32_t> find(std::string_view name) {
    const auto& subs = substitutions();
    if (auto it = subs.find(name); it != subs.end()) return it->second;
    return find(name, kEntries, kEntryCount);
}

Substitution::Substitution(std::string_view name, std::span<const uint32_t> words) : name_(name) {
    if (!substitutions().emplace(name_, words).second)
        throw std::logic_error("spirv::Substitution: '" + name_ + "' is already substituted");
}

Substitution::~Substitution() { substitutions().erase(name_); }

} // namespace fg::spirv
