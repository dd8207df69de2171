#pragma once
// Random numbers that are the same on every machine and standard library: an integer hash
// (the splitmix64 finalizer: Steele et al., "Fast splittable pseudorandom number generators",
// 2014) keyed by (seed, index, stream), and uniform doubles built from its top 53 bits. The
// procedural groom and the per-strand seeds use only these and IEEE +,-,*,/,sqrt, never
// std:: distributions (their algorithms differ between standard libraries).
#include <cstdint>

namespace fg::scene {

constexpr uint64_t mix64(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// A hash of three keys; chained so that (a, b, c) and (b, a, c) differ.
constexpr uint64_t hash3(uint64_t a, uint64_t b, uint64_t c) {
    return mix64(mix64(mix64(a) ^ b) ^ c);
}

// Uniform in [0, 1).
constexpr double unit_double(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

// The per-strand seed the renderer's sample sequences start from (docs/model.md 1.6).
constexpr uint32_t strand_seed(uint64_t groom_seed, uint64_t strand) {
    return static_cast<uint32_t>(hash3(groom_seed, strand, 0x5eedu) >> 32);
}

} // namespace fg::scene
