#include "model/strand_samples_ref.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace fg::model {

uint32_t strand_hash(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

uint32_t strand_hash2(uint32_t a, uint32_t b) {
    return strand_hash(a ^ strand_hash(b + 0x9e3779b9u));
}

float strand_unit_float(uint32_t u) {
    return static_cast<float>(u >> 8) * 0x1p-24f;
}

std::pair<float, float> strand_hash_xi(uint32_t seed, uint32_t i) {
    const uint32_t h = strand_hash2(seed, i);
    return {strand_unit_float(h), strand_unit_float(strand_hash(h ^ 0x5bd1e995u))};
}

uint32_t strand_permute(uint32_t i, uint32_t len, uint32_t seed) {
    if (len <= 1u)
        return 0u;
    const uint32_t w = static_cast<uint32_t>(std::bit_width(len - 1u)); // findMSB + 1
    const uint32_t mask = (1u << w) - 1u;
    const uint32_t half_w = (w + 1u) / 2u;
    const uint32_t k0 = strand_hash(seed);
    const uint32_t k1 = strand_hash(k0);
    uint32_t x = i;
    do {
        x = (x ^ k0) & mask;
        x = (x * 0xe170893du) & mask;
        x ^= x >> half_w;
        x = (x + k1) & mask;
        x = (x * 0x0929eb3fu) & mask;
        x ^= (x & mask) >> 1;
        x = (x * (k0 | 1u)) & mask;
        x ^= x >> half_w;
    } while (x >= len);
    return x;
}

StrandSampleSet strand_sample_set(uint32_t strand_id, uint32_t stream, uint32_t n) {
    StrandSampleSet set;
    set.n = std::clamp(n, 1u, gpu::kStrandSamplesMax);
    set.seed = strand_hash2(strand_id, stream * 0x68e31da4u + 0x1b873593u);
    uint32_t r = static_cast<uint32_t>(std::sqrt(static_cast<float>(set.n)));
    while (r * r > set.n)
        --r;
    while ((r + 1u) * (r + 1u) <= set.n)
        ++r;
    uint32_t m = r;
    while (set.n % m != 0u)
        --m;
    set.m = m;
    set.k = set.n / m;
    return set;
}

namespace {
uint32_t stratum_fixed(uint32_t j, uint32_t n, uint32_t d) {
    constexpr uint32_t kB = 1u << 24;
    const uint32_t qB = kB / n, rB = kB % n;
    const uint32_t lo = j * qB + (j * rB + n - 1u) / n;
    const uint32_t hi = (j + 1u) * qB + ((j + 1u) * rB + n - 1u) / n;
    return lo + static_cast<uint32_t>((uint64_t(d) * uint64_t(hi - lo)) >> 24);
}
} // namespace

std::pair<uint32_t, uint32_t> strand_sample_fixed(const StrandSampleSet& set, uint32_t i) {
    const uint32_t a = i % set.m, b = i / set.m;
    const uint32_t sx = a * set.k + strand_permute(b, set.k, set.seed ^ 0xa511e9b3u);
    const uint32_t sy = b * set.m + strand_permute(a, set.m, set.seed ^ 0x63d83595u);
    const uint32_t h = strand_hash2(set.seed, i);
    const uint32_t dx = h >> 8;
    const uint32_t dy = strand_hash(h ^ 0x2c1b3c6du) >> 8;
    return {stratum_fixed(sx, set.n, dx), stratum_fixed(sy, set.n, dy)};
}

std::pair<float, float> strand_sample(const StrandSampleSet& set, uint32_t i) {
    const auto [u, v] = strand_sample_fixed(set, i);
    return {static_cast<float>(u) * 0x1p-24f, static_cast<float>(v) * 0x1p-24f};
}

} // namespace fg::model
