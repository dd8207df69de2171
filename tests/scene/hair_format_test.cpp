// Cem Yuksel's .hair format: what the writer produces reads back bit-exactly, the header is laid
// out as the spec says, and bad files fail with the file and the byte offset.
#include "scene/hair_format.h"
#include "scene/hair_reader.h"
#include "scene/hair_writer.h"
#include "scene_test_util.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fg::test {
namespace {

using scene::Groom;
namespace hf = scene::hair_format;

Groom make_groom(const std::vector<std::size_t>& counts, bool vary_radius) {
    Groom g;
    g.source = "test";
    g.strand_offsets.push_back(0);
    for (std::size_t s = 0; s < counts.size(); ++s) {
        for (std::size_t i = 0; i < counts[s]; ++i) {
            g.points.push_back({float(s) * 0.25f, float(i) * 0.1f + 0.01f * float(s), -float(i) * 0.03f});
            g.radii.push_back(vary_radius ? 0.01f + 0.001f * float(i) : 0.02f);
        }
        g.strand_offsets.push_back(static_cast<uint32_t>(g.points.size()));
    }
    return g;
}

template <class T> T read_at(const std::vector<std::byte>& b, std::size_t at) {
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    return v;
}

TEST(HairFormat, RoundTripWithSegmentsAndThicknessArrays) {
    const Groom g = make_groom({2, 5, 17, 3}, true);
    const std::vector<std::byte> bytes = scene::serialize_hair(g, "round trip");
    EXPECT_EQ(read_at<uint32_t>(bytes, hf::kFlagsAt), hf::kHasSegments | hf::kHasPoints | hf::kHasThickness);
    EXPECT_EQ(bytes.size(), 128u + 2 * 4 + 12 * 27 + 4 * 27);
    const Groom back = scene::parse_hair(bytes, "rt.hair");
    EXPECT_EQ(back.points, g.points);
    EXPECT_EQ(back.strand_offsets, g.strand_offsets);
    EXPECT_EQ(back.radii, g.radii); // 2r / 2 is exact in binary floating point
}

TEST(HairFormat, RoundTripWithDefaultsOnly) {
    const Groom g = make_groom({6, 6, 6}, false);
    const auto bytes = scene::serialize_hair(g);
    EXPECT_EQ(read_at<uint32_t>(bytes, hf::kFlagsAt), hf::kHasPoints);
    EXPECT_EQ(read_at<uint32_t>(bytes, hf::kDefaultSegmentsAt), 5u);
    EXPECT_EQ(read_at<float>(bytes, hf::kDefaultThicknessAt), 0.04f);
    EXPECT_EQ(bytes.size(), 128u + 12 * 18);
    const Groom back = scene::parse_hair(bytes, "d.hair");
    EXPECT_EQ(back.points, g.points);
    EXPECT_EQ(back.radii, g.radii);
    EXPECT_EQ(back.strand_offsets, g.strand_offsets);
}

TEST(HairFormat, HeaderFollowsTheSpec) {
    const auto bytes = scene::serialize_hair(make_groom({2, 3}, true), "made by a test");
    ASSERT_GE(bytes.size(), 128u);
    EXPECT_EQ(std::memcmp(bytes.data(), "HAIR", 4), 0);
    EXPECT_EQ(read_at<uint32_t>(bytes, 4), 2u);
    EXPECT_EQ(read_at<uint32_t>(bytes, 8), 5u);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(bytes.data()) + 40), "made by a test");
    // Segments array right after the header: 1 and 2 segments.
    EXPECT_EQ(read_at<uint16_t>(bytes, 128), 1u);
    EXPECT_EQ(read_at<uint16_t>(bytes, 130), 2u);
}

TEST(HairFormat, WriteHairToAFileAndLoadIt) {
    const ScratchDir dir;
    const Groom g = make_groom({4, 9}, true);
    scene::write_hair(dir / "g.hair", g);
    const Groom back = scene::load_hair(dir / "g.hair");
    EXPECT_EQ(back.points, g.points);
}

TEST(HairFormat, TransparencyAndColourArraysAreSkippedWithTheirSizesChecked) {
    // Hand-built: 1 strand of 2 points, with every optional array.
    Bytes b;
    b.put(hf::kSignature);
    b.put(uint32_t{1}).put(uint32_t{2}).put(uint32_t{hf::kKnownFlags}).put(uint32_t{1});
    b.pad_to(128);
    b.put(uint16_t{1});
    for (float v : {0.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.put(v);
    b.put(0.2f).put(0.1f);           // thickness
    b.put(0.5f).put(0.5f);           // transparency
    for (int i = 0; i < 6; ++i) b.put(1.0f); // colour
    const Groom g = scene::parse_hair(b.data(), "full.hair");
    EXPECT_EQ(g.radii, (std::vector<float>{0.1f, 0.05f}));
    auto cut = b.data();
    cut.pop_back();
    EXPECT_TRUE(throws_input_error([&] { scene::parse_hair(cut, "full.hair"); }, {"full.hair", "byte"}));
}

TEST(HairFormat, BadFilesNameTheFileAndByteOffset) {
    const auto good = scene::serialize_hair(make_groom({3, 4}, true));
    auto parse = [](std::vector<std::byte> b) { return [b] { scene::parse_hair(b, "bad.hair"); }; };
    auto with = [&](std::size_t at, auto v) {
        auto b = good;
        std::memcpy(b.data() + at, &v, sizeof v);
        return b;
    };
    EXPECT_TRUE(throws_input_error(parse({}), {"bad.hair", "byte 0", "128-byte header"}));
    EXPECT_TRUE(throws_input_error(parse(with(0, uint32_t{0x52494148 ^ 1})), {"bad.hair", "byte 0", "signature"}));
    EXPECT_TRUE(throws_input_error(parse(with(4, uint32_t{0})), {"bad.hair", "byte 4", "0 strands"}));
    EXPECT_TRUE(throws_input_error(parse(with(12, uint32_t{1u << 7 | hf::kHasPoints})), {"bad.hair", "byte 12", "reserved"}));
    EXPECT_TRUE(throws_input_error(parse(with(12, uint32_t{hf::kHasSegments})), {"bad.hair", "byte 12", "no points"}));
    // Segment counts that do not add up to the point count (sizes still consistent).
    EXPECT_TRUE(throws_input_error(parse(with(128, uint16_t{1})), {"bad.hair", "byte 128", "give 6 points", "says 7"}));
    // Truncated, and trailing garbage.
    auto cut = good;
    cut.resize(cut.size() - 1);
    EXPECT_TRUE(throws_input_error(parse(cut), {"bad.hair", "need", "bytes"}));
    auto longer = good;
    longer.push_back(std::byte{0});
    EXPECT_TRUE(throws_input_error(parse(longer), {"bad.hair", "the file has"}));
    // A header claiming 2^32 - 1 points is refused by the size check, not by an allocation.
    EXPECT_TRUE(throws_input_error(parse(with(8, uint32_t{0xffffffffu})), {"bad.hair", "4294967295 points"}));
    // Without a segments array, the default count must add up.
    const auto uniform = scene::serialize_hair(make_groom({3, 3}, false));
    auto u = uniform;
    const uint32_t big = 0xffffffffu;
    std::memcpy(u.data() + hf::kDefaultSegmentsAt, &big, 4);
    EXPECT_TRUE(throws_input_error(parse(u), {"bad.hair", "byte 16"}));
}

TEST(HairFormat, NonFiniteStrandsAndNegativeThicknessAreDropped) {
    Groom g = make_groom({3, 3, 3}, true);
    g.points[1].z = std::numeric_limits<float>::quiet_NaN();
    g.radii[7] = -1.0f;
    const auto bytes = scene::serialize_hair(g);
    scene::StrandDrops drops;
    const Groom back = scene::parse_hair(bytes, "nan.hair", &drops);
    EXPECT_EQ(back.strand_count(), 1u);
    EXPECT_EQ(drops.non_finite, 2u);
    EXPECT_EQ(back.dropped_strands, 2u);
}

TEST(HairFormat, TheWriterRefusesAStrandTooLongForTheFormat) {
    const Groom g = make_groom({65537}, false);
    EXPECT_TRUE(throws_input_error([&] { scene::serialize_hair(g); }, {"65537 points"}));
}

} // namespace
} // namespace fg::test
