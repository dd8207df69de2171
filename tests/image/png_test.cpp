// The PNG preview: tone mapping to 8-bit sRGB (expected codes computed by hand from the
// IEC 61966-2-1 curve, away from rounding ties), alpha handling, and the file read back with
// libpng itself.
#include "core/error.h"
#include "image/png_writer.h"
#include "scratch_dir.h"

#include <png.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace fg::test {
namespace {

using image::Image;
using image::SampleType;

struct Png {
    uint32_t width = 0, height = 0, channels = 0;
    std::vector<uint8_t> pixels;
};

// libpng's simplified reader, in the file's own format (no conversion).
Png read_png(const std::filesystem::path& path) {
    png_image img;
    std::memset(&img, 0, sizeof(img));
    img.version = PNG_IMAGE_VERSION;
    EXPECT_NE(png_image_begin_read_from_file(&img, path.c_str()), 0) << img.message;
    Png out;
    out.width = img.width;
    out.height = img.height;
    out.channels = PNG_IMAGE_PIXEL_CHANNELS(img.format);
    EXPECT_EQ(img.format & PNG_FORMAT_FLAG_LINEAR, 0u); // 8-bit, sRGB-encoded
    out.pixels.resize(PNG_IMAGE_SIZE(img));
    EXPECT_NE(png_image_finish_read(&img, nullptr, out.pixels.data(), 0, nullptr), 0) << img.message;
    png_image_free(&img);
    return out;
}

Image rgba(const std::vector<float>& r, const std::vector<float>& g, const std::vector<float>& b,
           const std::vector<float>& a, int w, int h) {
    Image img(w, h);
    img.add("R", SampleType::Half).values = r;
    img.add("G", SampleType::Half).values = g;
    img.add("B", SampleType::Half).values = b;
    img.add("A", SampleType::Half).values = a;
    return img;
}

TEST(Png, ClampCurveWritesSrgbCodes) {
    ScratchDir dir;
    // 0 -> 0, 0.002 (linear segment: 12.92 x) -> 6.59 -> 7, 0.2 -> 123.55 -> 124, 1 -> 255,
    // 2 -> clamped 255, -1 and NaN -> 0.
    const Image img = rgba({0.0f, 0.002f, 0.2f}, {1.0f, 2.0f, -1.0f}, {std::nanf(""), 0.2f, 0.0f},
                           {1, 1, 1}, 3, 1);
    image::write_png(dir / "p.png", img);
    const Png png = read_png(dir / "p.png");
    ASSERT_EQ(png.width, 3u);
    ASSERT_EQ(png.height, 1u);
    ASSERT_EQ(png.channels, 3u); // alpha dropped by default: colour over black
    EXPECT_EQ(png.pixels, (std::vector<uint8_t>{0, 255, 0, 7, 255, 124, 124, 0, 0}));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"p.png"});
}

TEST(Png, ExposureAndReinhard) {
    ScratchDir dir;
    const Image img = rgba({0.5f, 3.0f}, {1.5f, 0.0f}, {0.0f, 1.0f}, {1, 1}, 2, 1);
    image::PngOptions o;
    o.tone.exposure_stops = -1.0f; // halves: 0.5 -> 0.25 -> 136.96 -> 137
    o.tone.curve = image::ToneCurve::Clamp;
    image::write_png(dir / "e.png", img, o);
    EXPECT_EQ(read_png(dir / "e.png").pixels[0], 137);
    // Reinhard x / (1 + x): 3 -> 0.75 -> 224.6 -> 225; 1.5 * 2 = 3 at +1 stop -> 225.
    o.tone.exposure_stops = 0.0f;
    o.tone.curve = image::ToneCurve::Reinhard;
    image::write_png(dir / "r.png", img, o);
    EXPECT_EQ(read_png(dir / "r.png").pixels[3], 225);
    o.tone.exposure_stops = 1.0f;
    image::write_png(dir / "r1.png", img, o);
    EXPECT_EQ(read_png(dir / "r1.png").pixels[1], 225);
}

TEST(Png, KeepAlphaWritesStraightAlpha) {
    ScratchDir dir;
    // Premultiplied 0.1 at A = 0.5 is straight 0.2 -> 124; A = 0 gives black, transparent.
    const Image img = rgba({0.1f, 0.3f}, {0.5f, 0.0f}, {0.0f, 0.0f}, {0.5f, 0.0f}, 2, 1);
    image::PngOptions o;
    o.keep_alpha = true;
    image::write_png(dir / "a.png", img, o);
    const Png png = read_png(dir / "a.png");
    ASSERT_EQ(png.channels, 4u);
    EXPECT_EQ(png.pixels, (std::vector<uint8_t>{124, 255, 0, 128, 0, 0, 0, 0}));
}

TEST(Png, LayersAndErrors) {
    ScratchDir dir;
    Image img(1, 1);
    for (const char* n : {"diffuse.R", "diffuse.G", "diffuse.B"}) img.add(n, SampleType::Half).values = {0.2f};
    image::PngOptions o;
    o.layer = "diffuse";
    image::write_png(dir / "d.png", img, o);
    EXPECT_EQ(read_png(dir / "d.png").pixels, (std::vector<uint8_t>{124, 124, 124}));
    // No beauty R, G, B.
    EXPECT_THROW(image::write_png(dir / "x.png", img), std::out_of_range);
    // Unwritable targets: no file, no temporary.
    std::filesystem::create_directory(dir / "dir.png");
    EXPECT_THROW(image::write_png(dir / "dir.png", img, o), InputError);
    EXPECT_THROW(image::write_png(dir / "missing/x.png", img, o), InputError);
    EXPECT_EQ(dir.entries().size(), 2u); // d.png and the directory
}

} // namespace
} // namespace fg::test
