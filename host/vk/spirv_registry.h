#pragma once
// SPIR-V embedded at build time (cmake/compile_shaders.cmake). Product programs live in
// fg::spirv, test programs (linked into the test binary only) in fg::spirv_test.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace fg::spirv {

struct Entry {
    const char* name;
    const uint32_t* words;
    std::size_t word_count;
};

extern const Entry kEntries[];
extern const std::size_t kEntryCount;

// The program called `name` in `entries`; throws fg::Error naming the program if absent.
std::span<const uint32_t> find(std::string_view name, const Entry* entries, std::size_t count);
inline std::span<const uint32_t> find(std::string_view name) {
    return find(name, kEntries, kEntryCount);
}

} // namespace fg::spirv

namespace fg::spirv_test {
extern const fg::spirv::Entry kEntries[];
extern const std::size_t kEntryCount;
inline std::span<const uint32_t> find(std::string_view name) {
    return fg::spirv::find(name, kEntries, kEntryCount);
}
} // namespace fg::spirv_test
