// TressFX .tfx reading: the real assets load with the counts in ../shared/data/README.md, and
// every class of bad file gives an InputError naming the file and the byte offset.
#include "scene/tfx_reader.h"
#include "scene_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fg::test {
namespace {

using scene::Groom;
using scene::parse_tfx;
using scene::StrandDrops;

// A v4 file: 160-byte header, positions as 4 floats per vertex right after it.
Bytes tfx_v4(uint32_t strands, uint32_t per_strand, const std::vector<glm::vec3>& points) {
    Bytes b;
    b.put(4.0f).put(strands).put(per_strand).put(uint32_t{160});
    b.pad_to(160);
    for (const glm::vec3& p : points) b.put(p.x).put(p.y).put(p.z).put(1.0f);
    return b;
}

// A v3 file: 296-byte header, the positions' offset in word 36, 3 floats per vertex.
Bytes tfx_v3(uint32_t strands, uint32_t per_strand, const std::vector<glm::vec3>& points) {
    Bytes b;
    b.put(3.0f).put(strands).put(per_strand);
    b.pad_to(296);
    b.set(144, uint32_t{296});
    for (const glm::vec3& p : points) b.put(p.x).put(p.y).put(p.z);
    return b;
}

std::vector<glm::vec3> straight_strands(uint32_t strands, uint32_t per_strand) {
    std::vector<glm::vec3> p;
    for (uint32_t s = 0; s < strands; ++s)
        for (uint32_t v = 0; v < per_strand; ++v)
            p.push_back({float(s), float(v) * 0.5f, 0.0f});
    return p;
}

TEST(TfxReader, RealAssetsLoadWithTheDocumentedCounts) {
    struct Case {
        const char* file;
        std::size_t strands, per_strand;
    } cases[] = {{"bear/bear.tfx", 48113, 4},
                 {"ratboy/ratboy_mohawk.tfx", 2228, 32},
                 {"sintel/sintel_hair.tfx", 228, 32}};
    for (const Case& c : cases) {
        StrandDrops drops;
        const Groom g = scene::load_tfx(shared_data() / c.file, &drops);
        EXPECT_EQ(g.strand_count(), c.strands) << c.file;
        EXPECT_EQ(drops.total(), 0u) << c.file << ": " << drops.summary();
        EXPECT_EQ(g.points.size(), c.strands * c.per_strand) << c.file;
        EXPECT_EQ(g.radii.size(), g.points.size());
        for (std::size_t s = 0; s < g.strand_count(); ++s)
            ASSERT_EQ(g.point_count(s), c.per_strand) << c.file << " strand " << s;
    }
}

TEST(TfxReader, BearRootsAreWhereTheFileSaysInFloats) {
    // The first vertex of bear.tfx sits at byte 296 (xxd: 074c cfc1 905a a940 1235 88c2).
    const Groom g = scene::load_tfx(shared_data() / "bear/bear.tfx");
    EXPECT_FLOAT_EQ(g.points[0].x, -25.912123f);
    EXPECT_FLOAT_EQ(g.points[0].y, 5.2923050f);
    EXPECT_FLOAT_EQ(g.points[0].z, -68.103653f);
}

TEST(TfxReader, Version3And4GiveTheSameStrands) {
    const auto pts = straight_strands(3, 5);
    Bytes v3 = tfx_v3(3, 5, pts), v4 = tfx_v4(3, 5, pts);
    const Groom a = parse_tfx(v3.data(), "a.tfx"), b = parse_tfx(v4.data(), "b.tfx");
    ASSERT_EQ(a.points.size(), 15u);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.strand_offsets, b.strand_offsets);
    EXPECT_EQ(a.points[7], pts[7]);
    for (float r : a.radii) EXPECT_EQ(r, 1.0f); // no thickness array: factor 1
}

TEST(TfxReader, PerStrandThicknessBecomesEachPointsRadiusFactor) {
    Bytes b = tfx_v4(2, 3, straight_strands(2, 3));
    const uint32_t at = static_cast<uint32_t>(b.size());
    b.put(0.5f).put(2.0f);
    b.set(24, at);
    const Groom g = parse_tfx(b.data(), "t.tfx");
    EXPECT_EQ(g.radii, (std::vector<float>{0.5f, 0.5f, 0.5f, 2.0f, 2.0f, 2.0f}));
}

TEST(TfxReader, TruncatedAndInconsistentFilesNameTheByteOffset) {
    Bytes ok = tfx_v4(2, 4, straight_strands(2, 4));
    auto parse = [](std::vector<std::byte> bytes) {
        return [bytes] { parse_tfx(bytes, "bad.tfx"); };
    };
    // Empty and header-only truncations.
    EXPECT_TRUE(throws_input_error(parse({}), {"bad.tfx", "byte 0", "version"}));
    {
        auto b = ok.data();
        b.resize(100);
        EXPECT_TRUE(throws_input_error(parse(b), {"bad.tfx", "byte 0", "header", "ends at byte 100"}));
    }
    // Positions cut short.
    {
        auto b = ok.data();
        b.resize(b.size() - 4);
        EXPECT_TRUE(throws_input_error(parse(b), {"bad.tfx", "byte 160", "2 strands x 4 vertices"}));
    }
    // Unknown version.
    {
        Bytes b = ok;
        b.set(0, 2.5f);
        EXPECT_TRUE(throws_input_error(parse(b.data()), {"bad.tfx", "byte 0", "version 2.5"}));
    }
    // Zero strands; zero and absurd vertex counts.
    {
        Bytes b = ok;
        b.set(4, uint32_t{0});
        EXPECT_TRUE(throws_input_error(parse(b.data()), {"bad.tfx", "byte 4", "0 strands"}));
        b = ok;
        b.set(8, uint32_t{0});
        EXPECT_TRUE(throws_input_error(parse(b.data()), {"bad.tfx", "byte 8", "vertices per strand"}));
    }
    // The positions' offset inside the header, or past the end.
    {
        Bytes b = ok;
        b.set(12, uint32_t{8});
        EXPECT_TRUE(throws_input_error(parse(b.data()), {"bad.tfx", "byte 12", "inside the 160-byte header"}));
        b.set(12, uint32_t{0xfffffff0u});
        EXPECT_TRUE(throws_input_error(parse(b.data()), {"bad.tfx", "byte 4294967280"}));
        b = ok;
        b.set(12, uint32_t{0});
        EXPECT_TRUE(throws_input_error(parse(b.data()), {"bad.tfx", "byte 12", "no positions"}));
    }
    // A thickness array past the end.
    {
        Bytes b = ok;
        b.set(24, static_cast<uint32_t>(b.size()));
        EXPECT_TRUE(throws_input_error(parse(b.data()), {"bad.tfx", "thickness"}));
    }
}

TEST(TfxReader, AHeaderClaimingBillionsOfPointsFailsBeforeAllocating) {
    // 2^32 - 1 strands x 65536 vertices: ~2^48 vertices claimed by a 160-byte file. The error
    // must come from the size check (a bad_alloc or a long run would fail this test).
    Bytes b;
    b.put(4.0f).put(uint32_t{0xffffffffu}).put(uint32_t{65536}).put(uint32_t{160});
    b.pad_to(160);
    EXPECT_TRUE(throws_input_error([&] { parse_tfx(b.data(), "huge.tfx"); },
                                   {"huge.tfx", "byte 160", "4294967295 strands", "file ends at byte 160"}));
    Bytes v3;
    v3.put(3.0f).put(uint32_t{1u << 31}).put(uint32_t{2});
    v3.pad_to(296);
    v3.set(144, uint32_t{296});
    EXPECT_TRUE(throws_input_error([&] { parse_tfx(v3.data(), "huge3.tfx"); }, {"huge3.tfx", "byte 296"}));
}

TEST(TfxReader, NonFiniteAndDegenerateStrandsAreDroppedAndCounted) {
    auto pts = straight_strands(5, 3);
    pts[1].y = std::numeric_limits<float>::quiet_NaN();      // strand 0: NaN
    pts[3 * 2 + 2].x = std::numeric_limits<float>::infinity(); // strand 2: Inf
    for (int v = 0; v < 3; ++v) pts[3 * 3 + v] = {7.0f, 7.0f, 7.0f}; // strand 3: zero length
    Bytes b = tfx_v4(5, 3, pts);
    StrandDrops drops;
    const Groom g = parse_tfx(b.data(), "some.tfx", &drops);
    EXPECT_EQ(g.strand_count(), 2u);
    EXPECT_EQ(drops.non_finite, 2u);
    EXPECT_EQ(drops.zero_length, 1u);
    EXPECT_EQ(g.dropped_strands, 3u);
    EXPECT_EQ(g.points[0], pts[3]); // strand 1 comes first
    EXPECT_EQ(drops.summary(), "1 strand (zero length), 2 strands (non-finite or negative values)");
}

TEST(TfxReader, SinglePointStrandsLeaveNothingAndSaySo) {
    Bytes b = tfx_v4(4, 1, straight_strands(4, 1));
    EXPECT_TRUE(throws_input_error([&] { parse_tfx(b.data(), "dots.tfx"); },
                                   {"dots.tfx", "no usable strands", "4 strands (single point)"}));
}

TEST(TfxReader, DuplicatePointsInsideAStrandAreMerged) {
    auto pts = straight_strands(1, 4);
    pts[2] = pts[1];
    Bytes b = tfx_v4(1, 4, pts);
    const Groom g = parse_tfx(b.data(), "dup.tfx");
    EXPECT_EQ(g.point_count(0), 3u);
}

TEST(TfxReader, MissingFileNamesIt) {
    EXPECT_TRUE(throws_input_error([] { scene::load_tfx("/nonexistent/x.tfx"); },
                                   {"/nonexistent/x.tfx", "cannot read", "no such file"}));
}

} // namespace
} // namespace fg::test
