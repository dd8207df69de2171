#pragma once
// What every fuzz target shares: bytes as a span, and the rule that a parser may only ever
// answer bad input with fg::InputError. Anything else escaping (bad_alloc, out_of_range, ...)
// is left uncaught, so libFuzzer reports it as a crash with the input that caused it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace fg::fuzz {

inline std::span<const std::byte> bytes(const uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const std::byte*>(data), size};
}

inline std::string_view text(const uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

} // namespace fg::fuzz
