// Per-strand canonical sample sets (docs/model.md 1.6): every shading point of a strand, in every
// frame, uses the same (xi1, xi2) set, seeded by the strand id and a stream (lobe), rotated into
// its own frame by the caller. Integer results only (32-bit, umulExtended for one 24x24-bit
// product; the divisions' float estimate is corrected to the exact quotient), so every device
// computes the same bits; host/model/strand_samples_ref.h is the same
// code in C++ (without the shortcuts below: the permutations tabled, one division per stratum)
// and the tests compare the two bit for bit.
//
// The set is a randomized correlated multi-jittered set (after Kensler 2013, "Correlated
// multi-jittered sampling"), for any n in [1, kStrandSamplesMax]: with n = m k, m the largest
// divisor of n not above sqrt(n), sample s = b m + a (column a < m, row b < k) lies in
//     xi1 stratum a k + sigma(b)   and   xi2 stratum b m + tau(a)   (strata of width 1/n),
// sigma, tau seeded permutations of [0, k) and [0, m), jittered uniformly inside the stratum.
// Guaranteed: each of the n strata of xi1 and each of the n strata of xi2 holds exactly one
// sample (n-rooks), and each cell of the m x k grid holds exactly one sample (multi-jitter;
// for prime n, m = 1 and this is the n-rooks property alone). Values are 24-bit fixed point,
// xi = u 2^-24 with u an integer, so they lie in [0, 1) and in their stratum exactly.
#ifndef FG_STRAND_SAMPLES_GLSL
#define FG_STRAND_SAMPLES_GLSL
#include "lobe_layout.h"
#include "lib/divide.glsl"

// lowbias32 (C. Wellons, hash-prospector): xorshift-multiply rounds, full avalanche.
uint strand_hash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

uint strand_hash2(uint a, uint b) { return strand_hash(a ^ strand_hash(b + 0x9e3779b9u)); }

// The top 24 bits as a float in [0, 1): exact.
float strand_unit_float(uint u) { return float(u >> 8) * (1.0 / 16777216.0); }

// An i.i.d.-looking uniform pair for sample i of stream `seed` (tests, jitter): not stratified.
vec2 strand_hash_xi(uint seed, uint i) {
    uint h = strand_hash2(seed, i);
    return vec2(strand_unit_float(h), strand_unit_float(strand_hash(h ^ 0x5bd1e995u)));
}

// A seeded permutation of [0, len): a bijection of the smallest power-of-two domain that
// covers len (xor, odd multiply, xorshift, add: each invertible mod 2^w), cycle-walked into
// [0, len). The walk ends: i lies on a cycle of the bijection that contains i itself.
uint strand_permute(uint i, uint len, uint seed) {
    if (len <= 1u) return 0u;
    int w = findMSB(len - 1u) + 1;
    uint mask = (1u << uint(w)) - 1u;
    uint half_w = uint(w + 1) / 2u;
    uint k0 = strand_hash(seed);
    uint k1 = strand_hash(k0);
    uint x = i;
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

// The seeds of a set's two permutations: sigma over its rows, tau over its columns.
const uint kStrandSigmaSalt = 0xa511e9b3u, kStrandTauSalt = 0x63d83595u;

struct StrandSampleSet {
    uint seed;
    uint n; // samples in the set
    uint m; // columns: the largest divisor of n not above sqrt(n)
    uint k; // rows: n / m
    // What every sample of the set divides by, once: 1 / n and 1 / m for divmod_small
    // (lib/divide.glsl), and
    // 2^24 / n and 2^24 mod n for the strata.
    float inv_n, inv_m;
    uint q_b, r_b;
    // Both permutations of a set with k <= kStrandPermuteTableLen (so m <= k too), tabled once
    // per set (strand_permute_table) instead of cycle-walked twice per sample: the same values,
    // a shift and a mask each. The default 50 diffuse and 30 specular rays fit, as does any n up
    // to 256 whose grid has k <= 16.
    bool tabled;
    uvec2 sigma, tau; // sigma over [0, k), tau over [0, m); zero when not tabled
};

// Sets whose rows (and so columns) fit 4-bit entries in two words.
const uint kStrandPermuteTableLen = 16u;

// strand_permute(j, len, seed) for every j < len <= kStrandPermuteTableLen, entry j in bits
// [4 (j % 8), 4 (j % 8) + 4) of word j / 8.
uvec2 strand_permute_table(uint len, uint seed) {
    uvec2 t = uvec2(0u);
    for (uint j = 0u; j < len; ++j) {
        uint v = strand_permute(j, len, seed) << (4u * (j & 7u));
        if (j < 8u) t.x |= v;
        else t.y |= v;
    }
    return t;
}

uint strand_table_entry(uvec2 t, uint j) { return ((j < 8u ? t.x : t.y) >> (4u * (j & 7u))) & 15u; }

StrandSampleSet strand_sample_set(uint strand_id, uint stream, uint n) {
    StrandSampleSet set;
    set.n = clamp(n, 1u, kStrandSamplesMax);
    set.seed = strand_hash2(strand_id, stream * 0x68e31da4u + 0x1b873593u);
    uint r = uint(sqrt(float(set.n)));
    while (r * r > set.n) --r;
    while ((r + 1u) * (r + 1u) <= set.n) ++r;
    uint m = r;
    while (set.n % m != 0u) --m;
    set.m = m;
    set.k = set.n / m;
    set.inv_n = 1.0 / float(set.n);
    set.inv_m = 1.0 / float(set.m);
    set.q_b = 16777216u / set.n;
    set.r_b = 16777216u % set.n;
    set.tabled = set.k <= kStrandPermuteTableLen;
    set.sigma = set.tau = uvec2(0u);
    if (set.tabled) {
        set.sigma = strand_permute_table(set.k, set.seed ^ kStrandSigmaSalt);
        set.tau = strand_permute_table(set.m, set.seed ^ kStrandTauSalt);
    }
    return set;
}

// 24-bit fixed-point u in stratum j of n (width 2^24 / n): u in [ceil(j 2^24 / n),
// ceil((j + 1) 2^24 / n)), picked by the 24-bit jitter d. j rB < n^2 <= 2^30: no overflow.
// (qB, rB: 2^24 = qB n + rB; the quotient below is at most n, its numerator under 2^31.) One
// division: with j rB + n - 1 = c n + r, the next stratum's ceil((j + 1) rB / n) is c + 1 when
// r + rB >= n and c otherwise (r, rB < n), so the width is qB or qB + 1.
uint strand_stratum_fixed(StrandSampleSet set, uint j, uint d) {
    uint n = set.n, qB = set.q_b, rB = set.r_b;
    uvec2 c = divmod_small(j * rB + n - 1u, n, set.inv_n); // ceil(j rB / n), and r
    uint lo = j * qB + c.x;
    uint width = qB + (c.y + rB >= n ? 1u : 0u);
    uint msb, lsb;
    umulExtended(d, width, msb, lsb);
    return lo + ((msb << 8) | (lsb >> 24));
}

// Sample i (0 <= i < n) as 24-bit fixed point: xi = u * 2^-24.
uvec2 strand_sample_fixed(StrandSampleSet set, uint i) {
    uvec2 ba = divmod_small(i, set.m, set.inv_m);
    uint a = ba.y, b = ba.x;
    // (lavapipe runs both sides of this `if` under a mask, so a tabled sample still pays one
    // pass of each walk; the table saves the further passes, which run for the slowest lane.)
    uint sigma_b, tau_a;
    if (set.tabled) {
        sigma_b = strand_table_entry(set.sigma, b);
        tau_a = strand_table_entry(set.tau, a);
    } else {
        sigma_b = strand_permute(b, set.k, set.seed ^ kStrandSigmaSalt);
        tau_a = strand_permute(a, set.m, set.seed ^ kStrandTauSalt);
    }
    uint sx = a * set.k + sigma_b;
    uint sy = b * set.m + tau_a;
    uint h = strand_hash2(set.seed, i);
    uint dx = h >> 8;
    uint dy = strand_hash(h ^ 0x2c1b3c6du) >> 8;
    return uvec2(strand_stratum_fixed(set, sx, dx), strand_stratum_fixed(set, sy, dy));
}

vec2 strand_sample(StrandSampleSet set, uint i) {
    uvec2 u = strand_sample_fixed(set, i);
    return vec2(u) * (1.0 / 16777216.0);
}

#endif
