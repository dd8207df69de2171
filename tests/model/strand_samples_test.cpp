// Per-strand canonical sample sets (docs/model.md 1.6): shaders/lib/strand_samples.glsl on the test
// device against host/model/strand_samples_ref.h bit for bit; the same set for every shading
// point of a strand, different sets for different strands and streams; the stratification the
// header promises (n-rooks in xi1 and xi2, one sample per cell of the m x k grid).
#include "lobe_test_layout.h"
#include "lobe_test_util.h"
#include "model/strand_samples_ref.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace fg::test {
namespace {

using namespace fg::test::lobes;

// Exactly one sample in each of the n strata of xi1 and of xi2, and in each m x k grid cell;
// values in [0, 1) (24-bit fixed point); m the largest divisor of n not above sqrt(n).
void expect_stratified(const std::vector<std::pair<uint32_t, uint32_t>>& s, uint32_t m, uint32_t k,
                       const char* what) {
    const uint32_t n = uint32_t(s.size());
    ASSERT_EQ(m * k, n) << what;
    uint32_t best = 1;
    for (uint32_t d = 1; d * d <= n; ++d)
        if (n % d == 0)
            best = d;
    EXPECT_EQ(m, best) << what << " n " << n;
    std::vector<int> sx(n, 0), sy(n, 0), cell(n, 0);
    for (auto [u, v] : s) {
        ASSERT_LT(u, 1u << 24);
        ASSERT_LT(v, 1u << 24);
        ++sx[(uint64_t(u) * n) >> 24];
        ++sy[(uint64_t(v) * n) >> 24];
        ++cell[((uint64_t(v) * k) >> 24) * m + ((uint64_t(u) * m) >> 24)];
    }
    for (uint32_t j = 0; j < n; ++j) {
        ASSERT_EQ(sx[j], 1) << what << ": xi1 stratum " << j << " of " << n;
        ASSERT_EQ(sy[j], 1) << what << ": xi2 stratum " << j << " of " << n;
        ASSERT_EQ(cell[j], 1) << what << ": grid cell " << j << " of " << m << " x " << k;
    }
}

TEST(StrandSamplesRef, PermutationsAreBijectionsAndSetsAreStratifiedForEveryN) {
    for (uint32_t len : {1u, 2u, 3u, 5u, 8u, 13u, 64u, 100u, 1000u, 32768u})
        for (uint32_t seed : {0u, 1u, 0xdeadbeefu}) {
            std::vector<int> hit(len, 0);
            for (uint32_t i = 0; i < len; ++i)
                ++hit[model::strand_permute(i, len, seed)];
            for (uint32_t j = 0; j < len; ++j)
                ASSERT_EQ(hit[j], 1) << len << " " << seed;
        }
    for (uint32_t n = 1; n <= 300; ++n)
        for (uint32_t strand : {0u, 7u, 123456789u}) {
            const model::StrandSampleSet set =
                model::strand_sample_set(strand, gpu::kStrandStreamDiffuse, n);
            std::vector<std::pair<uint32_t, uint32_t>> s;
            for (uint32_t i = 0; i < n; ++i)
                s.push_back(model::strand_sample_fixed(set, i));
            expect_stratified(s, set.m, set.k, "C++");
        }
    for (uint32_t n : {1024u, 4096u, 30000u, 32768u}) {
        const model::StrandSampleSet set =
            model::strand_sample_set(42, gpu::kStrandStreamSpecular, n);
        std::vector<std::pair<uint32_t, uint32_t>> s;
        for (uint32_t i = 0; i < n; ++i)
            s.push_back(model::strand_sample_fixed(set, i));
        expect_stratified(s, set.m, set.k, "C++ large");
    }
    // n is clamped to [1, kStrandSamplesMax].
    EXPECT_EQ(model::strand_sample_set(1, 0, 0).n, 1u);
    EXPECT_EQ(model::strand_sample_set(1, 0, 1u << 20).n, gpu::kStrandSamplesMax);
}

TEST(StrandSamplesRef, SetsAreRandomizedAcrossStrands) {
    // Across strands, (a) the jitter inside the xi1 strata, (b) the permutation sigma (the xi1
    // sub-stratum of sample 0 within its grid column, uniform over k) and (c) the same for tau
    // in xi2 are uniform: chi-square at alpha 0.01, Sidak over the three tests.
    const double alpha = sidak(0.01, 3);
    const uint32_t strands = 4096, n = 4096, side = 64; // m = k = 64
    std::vector<double> jitter(32, 0.0), sigma(side, 0.0), tau(side, 0.0);
    for (uint32_t s = 0; s < strands; ++s) {
        const model::StrandSampleSet set = model::strand_sample_set(s, 0, n);
        ASSERT_EQ(set.m, side);
        for (uint32_t i = 0; i < 16; ++i) {
            const double f = double(model::strand_sample_fixed(set, i).first) * 0x1p-24 * n;
            jitter[std::min<std::size_t>(31, std::size_t((f - std::floor(f)) * 32))] += 1.0;
        }
        const auto [u, v] = model::strand_sample_fixed(set, 0); // column 0, row 0
        sigma[(uint64_t(u) * n) >> 24] += 1.0;                  // stratum sigma(0) < k
        tau[(uint64_t(v) * n) >> 24] += 1.0;                    // stratum tau(0) < m
    }
    const std::vector<double> e_jitter(32, strands * 16 / 32.0),
        e_perm(side, double(strands) / side);
    EXPECT_GT(chi_square(jitter, e_jitter).p_value, alpha);
    EXPECT_GT(chi_square(sigma, e_perm).p_value, alpha);
    EXPECT_GT(chi_square(tau, e_perm).p_value, alpha);
}

class StrandSamplesGpu : public GpuTest {
  protected:
    std::vector<gpu::StrandSampleOut> run(const std::vector<gpu::StrandSampleQuery>& q) {
        return run_program<gpu::StrandSampleOut, gpu::StrandSampleQuery>(
            ctx(), "test_strand_samples_eval", gpu::kStrandSampleEvalBindingQueries,
            gpu::kStrandSampleEvalBindingOutput, std::span<const gpu::StrandSampleQuery>(q),
            q.size(), gpu::StrandSamplePush{uint32_t(q.size())}, q.size(),
            gpu::kStrandSampleEvalGroupSize);
    }
};

TEST_F(StrandSamplesGpu, GlslSetsAreBitIdenticalToTheReferenceAndStratified) {
    std::vector<gpu::StrandSampleQuery> q;
    const uint32_t strand_ids[] = {0u, 1u, 2u, 77u, 12345u, 0x7fffffffu, 0xffffffffu};
    // k <= 16 (the shader tables both permutations) and above (it walks them): 128 (8 x 16) and
    // 256 (16 x 16) at the table's limit, 17 and 34 (k = 17) just past it.
    const uint32_t sizes[] = {1u, 2u, 3u, 7u, 16u, 17u, 30u, 34u, 50u, 64u, 97u, 128u, 256u, 1000u, 4093u,
                              32767u, 32768u, 40000u};
    for (uint32_t s : strand_ids)
        for (uint32_t stream : {gpu::kStrandStreamDiffuse, gpu::kStrandStreamSpecular})
            for (uint32_t n : sizes) {
                // The largest sets (and the clamp of 40000 to kStrandSamplesMax): one strand each.
                if (n > 1000 && (s != 0xffffffffu || stream != gpu::kStrandStreamSpecular) &&
                    n != 40000u)
                    continue;
                if (n == 40000u && (s != 1u || stream != gpu::kStrandStreamDiffuse))
                    continue;
                const uint32_t nc = std::min(n, gpu::kStrandSamplesMax);
                for (uint32_t i = 0; i < nc; ++i)
                    q.push_back({s, stream, n, i, 0});
            }
    const auto out = run(q);
    std::map<std::tuple<uint32_t, uint32_t, uint32_t>, std::vector<std::pair<uint32_t, uint32_t>>>
        sets;
    for (std::size_t j = 0; j < q.size(); ++j) {
        const model::StrandSampleSet set =
            model::strand_sample_set(q[j].strand, q[j].stream, q[j].n);
        const auto ref = model::strand_sample_fixed(set, q[j].index);
        const auto [x1, x2] = model::strand_sample(set, q[j].index);
        ASSERT_EQ(out[j].fixed_point.x, ref.first) << j;
        ASSERT_EQ(out[j].fixed_point.y, ref.second) << j;
        ASSERT_EQ(std::bit_cast<uint32_t>(out[j].xi.x), std::bit_cast<uint32_t>(x1)) << j;
        ASSERT_EQ(std::bit_cast<uint32_t>(out[j].xi.y), std::bit_cast<uint32_t>(x2)) << j;
        ASSERT_EQ(out[j].hash, model::strand_hash(q[j].strand)) << j;
        ASSERT_EQ(out[j].permuted, model::strand_permute(q[j].index, q[j].n, q[j].strand)) << j;
        ASSERT_EQ(out[j].m, set.m);
        ASSERT_EQ(out[j].k, set.k);
        // xi is the fixed-point value exactly, in [0, 1).
        ASSERT_EQ(double(out[j].xi.x), double(out[j].fixed_point.x) * 0x1p-24);
        ASSERT_LT(out[j].xi.x, 1.0f);
        ASSERT_LT(out[j].xi.y, 1.0f);
        sets[{q[j].strand, q[j].stream, q[j].n}].push_back(
            {out[j].fixed_point.x, out[j].fixed_point.y});
    }
    for (const auto& [key, s] : sets) {
        const model::StrandSampleSet set =
            model::strand_sample_set(std::get<0>(key), std::get<1>(key), std::get<2>(key));
        expect_stratified(s, set.m, set.k, "GLSL");
    }
}

TEST_F(StrandSamplesGpu, EveryShadingPointOfAStrandGetsTheSameSetAndStrandsDiffer) {
    // 256 strands x 8 shading points x 50 samples, the shading points of a strand scattered over
    // the dispatch (different workgroups, different order).
    const uint32_t strands = 256, points = 8, n = 50;
    std::vector<gpu::StrandSampleQuery> q;
    for (uint32_t p = 0; p < points; ++p)
        for (uint32_t s = 0; s < strands; ++s)
            for (uint32_t i = 0; i < n; ++i)
                q.push_back({(s * 2654435761u) % 1000003u, 0, n, (i * 7 + p) % n, p});
    const auto out = run(q);
    std::map<uint32_t, std::vector<std::vector<uint64_t>>> by_strand; // strand -> point -> sample
    for (std::size_t j = 0; j < q.size(); ++j) {
        auto& v = by_strand[q[j].strand];
        v.resize(points, std::vector<uint64_t>(n));
        v[q[j].shading_point][q[j].index] =
            (uint64_t(out[j].fixed_point.x) << 32) | out[j].fixed_point.y;
    }
    ASSERT_EQ(by_strand.size(), strands);
    std::set<std::vector<uint64_t>> distinct;
    std::map<uint64_t, int> values;
    for (const auto& [strand, v] : by_strand) {
        for (uint32_t p = 1; p < points; ++p)
            ASSERT_EQ(v[p], v[0]) << "strand " << strand << " point " << p;
        distinct.insert(v[0]);
        for (uint64_t x : v[0])
            ++values[x];
    }
    // Different strands: all 256 sets distinct, and (48-bit values, jittered) no sample repeats.
    EXPECT_EQ(distinct.size(), strands);
    EXPECT_EQ(values.size(), std::size_t(strands) * n);
    // And the two streams of one strand differ.
    std::vector<gpu::StrandSampleQuery> s2;
    for (uint32_t i = 0; i < n; ++i) {
        s2.push_back({5, gpu::kStrandStreamDiffuse, n, i, 0});
        s2.push_back({5, gpu::kStrandStreamSpecular, n, i, 0});
    }
    const auto o2 = run(s2);
    int same = 0;
    for (uint32_t i = 0; i < n; ++i)
        same += o2[2 * i].fixed_point == o2[2 * i + 1].fixed_point;
    EXPECT_EQ(same, 0);
}

} // namespace
} // namespace fg::test
