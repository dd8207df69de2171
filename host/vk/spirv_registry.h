#pragma once
// SPIR-V embedded at build time (cmake/compile_shaders.cmake). Product programs live in
// fg::spirv, test programs (linked into the test binary only) in fg::spirv_test.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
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
// The product program `name`, or the words of a live Substitution for it.
std::span<const uint32_t> find(std::string_view name);

// Test only: while alive, find(name) returns `words` instead of the product program, so a test
// can run the product's own code path with a variant from the test registry (the planted-bug
// test of tests/golden). Not thread-safe; at most one per name. Nothing in the product makes one.
class Substitution {
public:
    Substitution(std::string_view name, std::span<const uint32_t> words);
    ~Substitution();
    Substitution(const Substitution&) = delete;
    Substitution& operator=(const Substitution&) = delete;

private:
    std::string name_;
};

} // namespace fg::spirv

namespace fg::spirv_test {
extern const fg::spirv::Entry kEntries[];
extern const std::size_t kEntryCount;
inline std::span<const uint32_t> find(std::string_view name) {
    return fg::spirv::find(name, kEntries, kEntryCount);
}
} // namespace fg::spirv_test
