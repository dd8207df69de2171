// OpenEXR output and input: every sample type round-trips, attributes reach the header (read
// back with OpenEXR itself, not our reader), half overflow and NaN are counted, failed writes
// leave nothing behind, and bad files are InputErrors that name the file.
#include "core/error.h"
#include "image/channel_names.h"
#include "image/exr_reader.h"
#include "image/exr_writer.h"
#include "scratch_dir.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <fstream>
#include <limits>

namespace fg::test {
namespace {

using image::Image;
using image::SampleType;
namespace ch = image::channel;

constexpr float kInf = std::numeric_limits<float>::infinity();

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

// A render-like image: beauty, AOVs, depth and ids, every value chosen to be exact in its type
// (half values are multiples of 1/64 below 2048), so the round trip must be bit-exact.
Image render_like(int w, int h) {
    Image img(w, h);
    for (const char* name : {ch::kR, ch::kG, ch::kB, ch::kA, ch::kDiffuseR, ch::kDiffuseG,
                             ch::kDiffuseB, ch::kSpecularR, ch::kSpecularG, ch::kSpecularB,
                             ch::kHairCoverage, ch::kDepth, ch::kStrandId})
        img.add(name, ch::default_type(name));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = img.index(x, y);
            int k = 0;
            for (auto& c : img.channels) {
                ++k;
                if (c.type == SampleType::Half) c.values[i] = float((x * 7 + y * 13 + k * 5) % 97) / 64.0f;
            }
            // Float depth: a value half cannot hold, and +inf for "no hit".
            img.values(ch::kDepth)[i] = (x + y) % 4 == 0 ? kInf : 1.0f + float(i) * 1.0e-6f;
            img.find(ch::kStrandId)->ids[i] = (x + y) % 4 == 0 ? ch::kNoId : 123456789u + uint32_t(i);
        }
    return img;
}

TEST(Exr, EveryChannelTypeRoundTripsExactly) {
    ScratchDir dir;
    const Image img = render_like(7, 5); // odd sizes: no accidental alignment
    const auto stats = image::write_exr(dir / "frame.exr", img);
    EXPECT_EQ(stats.clamped, 0u);
    EXPECT_EQ(stats.nan_replaced, 0u);

    const Image back = image::read_exr(dir / "frame.exr");
    ASSERT_EQ(back.width, 7);
    ASSERT_EQ(back.height, 5);
    ASSERT_EQ(back.channels.size(), img.channels.size());
    for (const auto& c : img.channels) {
        const image::Channel* b = back.find(c.name);
        ASSERT_NE(b, nullptr) << c.name;
        EXPECT_EQ(b->type, c.type) << c.name;
        EXPECT_EQ(b->values, c.values) << c.name;
        EXPECT_EQ(b->ids, c.ids) << c.name;
    }
}

TEST(Exr, FileHoldsTheTypesCompressionAndAttributes) {
    ScratchDir dir;
    image::ExrAttributes attrs;
    attrs.strings["furgather/device"] = "llvmpipe (LLVM 15.0.6, 256 bits)";
    attrs.strings["furgather/settings"] = R"({"spp": 16})";
    attrs.floats["furgather/seconds"] = 12.5f;
    attrs.ints["furgather/spp"] = 16;
    image::write_exr(dir / "frame.exr", render_like(4, 3), attrs);

    // Read back with OpenEXR directly, so a reader bug cannot hide a writer bug.
    Imf::InputFile file((dir / "frame.exr").c_str());
    const Imf::Header& h = file.header();
    EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
    EXPECT_EQ(h.channels().findChannel("R")->type, Imf::HALF);
    EXPECT_EQ(h.channels().findChannel("diffuse.G")->type, Imf::HALF);
    EXPECT_EQ(h.channels().findChannel("Z")->type, Imf::FLOAT);
    EXPECT_EQ(h.channels().findChannel("id")->type, Imf::UINT);
    EXPECT_EQ(h.findTypedAttribute<Imf::StringAttribute>("furgather/device")->value(),
              "llvmpipe (LLVM 15.0.6, 256 bits)");
    EXPECT_EQ(h.findTypedAttribute<Imf::StringAttribute>("furgather/settings")->value(), R"({"spp": 16})");
    EXPECT_EQ(h.findTypedAttribute<Imf::FloatAttribute>("furgather/seconds")->value(), 12.5f);
    EXPECT_EQ(h.findTypedAttribute<Imf::IntAttribute>("furgather/spp")->value(), 16);
    ASSERT_NE(h.findTypedAttribute<Imf::StringAttribute>(image::kVersionAttribute), nullptr);
    EXPECT_EQ(h.findTypedAttribute<Imf::StringAttribute>(image::kVersionAttribute)->value(),
              FURGATHER_VERSION);

    // And our reader returns them too.
    image::ExrAttributes back;
    image::read_exr(dir / "frame.exr", &back);
    EXPECT_EQ(back.strings.at("furgather/device"), attrs.strings.at("furgather/device"));
    EXPECT_EQ(back.floats.at("furgather/seconds"), 12.5f);
    EXPECT_EQ(back.ints.at("furgather/spp"), 16);
}

TEST(Exr, ReservedAttributeNamesAreRefused) {
    ScratchDir dir;
    image::ExrAttributes attrs;
    attrs.strings["compression"] = "none";
    EXPECT_THROW(image::write_exr(dir / "x.exr", render_like(2, 2), attrs), std::invalid_argument);
    EXPECT_TRUE(dir.entries().empty());
}

TEST(Exr, HalfOverflowClampsAndNanIsReplacedAndCounted) {
    ScratchDir dir;
    Image img(4, 1);
    auto& r = img.add("R", SampleType::Half).values;
    auto& z = img.add("Z", SampleType::Float).values;
    r = {1.0e5f, -1.0e5f, kInf, std::nanf("")};
    z = {std::nanf(""), kInf, -kInf, 70000.0f};
    const auto stats = image::write_exr(dir / "x.exr", img);
    EXPECT_EQ(stats.clamped, 3u);       // 1e5, -1e5, +inf in the half channel
    EXPECT_EQ(stats.nan_replaced, 2u);  // one in each channel
    // The warnings name the file and each channel, with its count.
    const std::vector<std::string> warnings = image::exr_write_warnings(dir / "x.exr", stats);
    const std::string file = (dir / "x.exr").string();
    EXPECT_EQ(warnings, (std::vector<std::string>{
                            "warning: " + file + ": channel R: 3 samples beyond the half-float range (+-65504) were clamped",
                            "warning: " + file + ": channel R: 1 sample NaN was written as 0 (a renderer bug: please report)",
                            "warning: " + file + ": channel Z: 1 sample NaN was written as 0 (a renderer bug: please report)"}));
    const Image back = image::read_exr(dir / "x.exr");
    EXPECT_EQ(back.values("R"), (std::vector<float>{65504.0f, -65504.0f, 65504.0f, 0.0f}));
    // Float keeps infinities (Z = +inf means no hit) and values beyond half's range.
    EXPECT_EQ(back.values("Z"), (std::vector<float>{0.0f, kInf, -kInf, 70000.0f}));
    // The caller's image is untouched.
    EXPECT_TRUE(std::isnan(img.values("R")[3]));
}

TEST(Exr, NonExactHalfValuesRoundToNearest) {
    ScratchDir dir;
    Image img(3, 1);
    img.add("R", SampleType::Half).values = {0.1f, 1.0f / 3.0f, 1000.7f};
    image::write_exr(dir / "x.exr", img);
    const Image back = image::read_exr(dir / "x.exr");
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_EQ(back.values("R")[i], float(Imath::half(img.values("R")[i]))) << i;
}

TEST(Exr, AFailedWriteLeavesNoFileAndNoTemporary) {
    ScratchDir dir;
    // The target is a directory: the rename (or the up-front check) must fail.
    std::filesystem::create_directory(dir / "frame.exr");
    const std::string msg = message_of([&] { image::write_exr(dir / "frame.exr", render_like(3, 3)); });
    EXPECT_NE(msg.find("frame.exr"), std::string::npos) << msg;
    EXPECT_TRUE(std::filesystem::is_directory(dir / "frame.exr"));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.exr"}); // no temporary left

    const std::string missing =
        message_of([&] { image::write_exr(dir / "no/such/dir/frame.exr", render_like(3, 3)); });
    EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
    EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(Exr, RewritingReplacesTheOldFileWhole) {
    ScratchDir dir;
    image::write_exr(dir / "frame.exr", render_like(8, 8));
    image::write_exr(dir / "frame.exr", render_like(3, 2));
    EXPECT_EQ(image::read_exr(dir / "frame.exr").width, 3);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.exr"});
}

TEST(Exr, MalformedImagesAreRefusedBeforeAnyFileIsMade) {
    ScratchDir dir;
    Image img(2, 2);
    img.add("R", SampleType::Half).values.resize(3); // 3 samples for 4 pixels
    EXPECT_THROW(image::write_exr(dir / "x.exr", img), std::invalid_argument);
    EXPECT_THROW(image::write_exr(dir / "x.exr", Image(2, 2)), std::invalid_argument); // no channels
    EXPECT_TRUE(dir.entries().empty());
}

TEST(Exr, ReadsTiledFilesWithAnOffsetDataWindow) {
    ScratchDir dir;
    const auto path = dir / "tiled.exr";
    // Written by OpenEXR itself: tiled, float, data window not at the origin.
    const int w = 5, h = 3;
    Imath::Box2i dw({10, 20}, {10 + w - 1, 20 + h - 1});
    Imf::Header header(dw, dw);
    header.setTileDescription(Imf::TileDescription(2, 2));
    header.channels().insert("R", Imf::Channel(Imf::FLOAT));
    header.channels().insert("G", Imf::Channel(Imf::FLOAT));
    header.channels().insert("B", Imf::Channel(Imf::FLOAT));
    std::vector<float> plane(std::size_t(w * h));
    for (std::size_t i = 0; i < plane.size(); ++i) plane[i] = float(i) + 0.25f;
    {
        Imf::TiledOutputFile out(path.c_str(), header);
        Imf::FrameBuffer fb;
        for (const char* n : {"R", "G", "B"})
            fb.insert(n, Imf::Slice::Make(Imf::FLOAT, plane.data(), dw));
        out.setFrameBuffer(fb);
        out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
    }
    const Image back = image::read_exr(path);
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    EXPECT_EQ(back.values("G"), plane);
    EXPECT_EQ(back.find("G")->type, SampleType::Float);
}

TEST(Exr, BadFilesAreInputErrorsNamingTheFile) {
    ScratchDir dir;
    EXPECT_NE(message_of([&] { image::read_exr(dir / "missing.exr"); }).find("missing.exr: no such file"),
              std::string::npos);
    std::ofstream(dir / "text.exr") << "this is not an image\n";
    EXPECT_NE(message_of([&] { image::read_exr(dir / "text.exr"); }).find("text.exr: not an OpenEXR file"),
              std::string::npos);
    std::ofstream(dir / "tiny.exr") << "v/";
    EXPECT_NE(message_of([&] { image::read_exr(dir / "tiny.exr"); }).find("not an OpenEXR file"),
              std::string::npos);
    EXPECT_NE(message_of([&] { image::read_exr(dir.path()); }).find("is a directory"), std::string::npos);
}

std::vector<char> file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void put_bytes(const std::filesystem::path& p, const std::vector<char>& bytes) {
    std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

TEST(Exr, TruncatedAndCorruptFilesAreInputErrors) {
    ScratchDir dir;
    image::write_exr(dir / "good.exr", render_like(16, 40));
    const std::vector<char> good = file_bytes(dir / "good.exr");
    // Cut at several places: inside the header, the offset table and the pixel data.
    for (std::size_t cut : {std::size_t(20), good.size() / 4, good.size() / 2, good.size() - 10}) {
        put_bytes(dir / "cut.exr", std::vector<char>(good.begin(), good.begin() + std::ptrdiff_t(cut)));
        const std::string msg = message_of([&] { image::read_exr(dir / "cut.exr"); });
        EXPECT_NE(msg.find("cut.exr"), std::string::npos) << cut << ": " << msg;
    }
    // A data window claiming 30000 x 30000 pixels must fail before anything that size exists.
    std::vector<char> huge = good;
    const std::string key = "dataWindow";
    auto at = std::search(huge.begin(), huge.end(), key.begin(), key.end());
    ASSERT_NE(at, huge.end());
    const std::size_t box = std::size_t(at - huge.begin()) + key.size() + 1 + 6 + 4; // name, "box2i", size
    const int32_t big = 29999;
    std::memcpy(&huge[box + 8], &big, 4);
    std::memcpy(&huge[box + 12], &big, 4);
    put_bytes(dir / "huge.exr", huge);
    const std::string msg = message_of([&] { image::read_exr(dir / "huge.exr"); });
    EXPECT_NE(msg.find("huge.exr"), std::string::npos) << msg;
}

} // namespace
} // namespace fg::test
