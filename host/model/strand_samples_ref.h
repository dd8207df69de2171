#pragma once
// The per-strand canonical sample sets of shaders/lib/strand_samples.glsl (docs/model.md 1.6), in
// C++: the same 32-bit integer arithmetic, so the two produce the same bits (tested). The set
// is a randomized correlated multi-jittered set: n-rooks in xi1 and xi2 for every n, one sample
// per cell of an m x k grid (m the largest divisor of n not above sqrt(n)); see the GLSL file.
#include "lobe_layout.h"

#include <cstdint>
#include <utility>

namespace fg::model {

uint32_t strand_hash(uint32_t x); // lowbias32
uint32_t strand_hash2(uint32_t a, uint32_t b);
float strand_unit_float(uint32_t u);                               // (u >> 8) * 2^-24, in [0, 1)
std::pair<float, float> strand_hash_xi(uint32_t seed, uint32_t i); // i.i.d.-looking pair
uint32_t strand_permute(uint32_t i, uint32_t len, uint32_t seed);  // seeded permutation of [0, len)

struct StrandSampleSet {
    uint32_t seed = 0;
    uint32_t n = 1; // samples, clamped to [1, kStrandSamplesMax]
    uint32_t m = 1; // grid columns (largest divisor of n <= sqrt(n))
    uint32_t k = 1; // grid rows, n / m
};

StrandSampleSet strand_sample_set(uint32_t strand_id, uint32_t stream, uint32_t n);
// Sample i as 24-bit fixed point (xi = u * 2^-24), and as floats.
std::pair<uint32_t, uint32_t> strand_sample_fixed(const StrandSampleSet& set, uint32_t i);
std::pair<float, float> strand_sample(const StrandSampleSet& set, uint32_t i);

} // namespace fg::model
