// Radiance .hdr input against files made by the test's own encoder (hdr_encoder.h): flat and
// run-length scanlines decode to exactly (m + 0.5) 2^(e - 136); floats survive RGBE within its
// quantization; every malformed or truncated input is an InputError naming the byte.
#include "core/error.h"
#include "hdr_encoder.h"
#include "image/hdr_reader.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <random>

namespace fg::test {
namespace {

using image::Image;

float decoded(const Rgbe& t, int c) {
    return t[3] == 0 ? 0.0f : static_cast<float>(std::ldexp(t[std::size_t(c)] + 0.5, int(t[3]) - 136));
}

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

std::string parse_error(const std::vector<std::byte>& bytes) {
    return message_of([&] { image::parse_hdr(bytes, "test.hdr"); });
}

std::vector<std::byte> bytes_of(const std::string& s) {
    std::vector<std::byte> out;
    append(out, s);
    return out;
}

// Rows that exercise every code path: long runs (split at 127), literals (split at 128), black
// texels (e = 0), and a first byte that is never 2 so flat rows cannot look run-length encoded.
std::vector<std::vector<Rgbe>> test_rows(std::size_t w, std::size_t h) {
    std::mt19937 rng(7);
    std::vector<std::vector<Rgbe>> rows(h, std::vector<Rgbe>(w));
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) {
            Rgbe& t = rows[y][x];
            switch (y % 4) {
            case 0: t = {200, 100, 50, 130}; break;                             // one long run
            case 1: t = {uint8_t(rng()), uint8_t(rng()), uint8_t(rng()), uint8_t(100 + rng() % 60)}; break;
            case 2: t = {uint8_t(x / 10), uint8_t(x % 3), 7, uint8_t((x / 50) % 2 ? 0 : 128)}; break;
            default: t = {uint8_t(x), uint8_t(255 - x % 256), uint8_t(x * 7), uint8_t(120 + x % 17)}; break;
            }
            if (t[0] == 2) t[0] = 3;
        }
    return rows;
}

void expect_decodes_to(const Image& img, const std::vector<std::vector<Rgbe>>& rows) {
    ASSERT_EQ(std::size_t(img.height), rows.size());
    ASSERT_EQ(std::size_t(img.width), rows[0].size());
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
        const auto& plane = img.values(names[c]);
        for (std::size_t y = 0; y < rows.size(); ++y)
            for (std::size_t x = 0; x < rows[y].size(); ++x)
                ASSERT_EQ(plane[y * rows[y].size() + x], decoded(rows[y][x], c))
                    << names[c] << " at " << x << "," << y;
    }
}

TEST(Hdr, RunLengthFlatAndMixedScanlinesDecodeExactly) {
    // 300 wide: the width's high byte is non-zero and runs longer than 127 must be split.
    const auto rows = test_rows(300, 8);
    const auto rle = encode_hdr(rows);
    const auto flat = encode_hdr(rows, std::vector<bool>(8, false));
    const auto mixed = encode_hdr(rows, {true, false, false, true, false, true, true, false});
    EXPECT_LT(rle.size(), flat.size()); // the encoder really produced runs
    expect_decodes_to(image::parse_hdr(rle, "rle.hdr"), rows);
    expect_decodes_to(image::parse_hdr(flat, "flat.hdr"), rows);
    expect_decodes_to(image::parse_hdr(mixed, "mixed.hdr"), rows);
}

TEST(Hdr, NarrowImagesAreAlwaysFlat) {
    // Below 8 pixels a row starting 2, 2, 0, 5 is a pixel, not a run-length header.
    std::vector<std::vector<Rgbe>> rows = {
        {Rgbe{2, 2, 0, 5}, Rgbe{1, 2, 3, 128}, Rgbe{0, 0, 0, 0}, Rgbe{255, 255, 255, 140}, Rgbe{9, 8, 7, 120}}};
    expect_decodes_to(image::parse_hdr(encode_hdr(rows, {false}), "narrow.hdr"), rows);
}

TEST(Hdr, FloatsSurviveWithinRgbeQuantization) {
    // RGBE keeps 8 mantissa bits relative to the largest component: with max in
    // [2^(e-1), 2^e) a step is 2^(e-8), and decoding at the bin centre leaves at most half a
    // step, 2^(e-9) <= max / 256.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> log10v(-3.0f, 4.0f);
    std::vector<std::vector<Rgbe>> rows(4, std::vector<Rgbe>(64));
    std::vector<std::array<float, 3>> values;
    for (auto& row : rows)
        for (auto& t : row) {
            std::array<float, 3> v{std::pow(10.0f, log10v(rng)), std::pow(10.0f, log10v(rng)),
                                   std::pow(10.0f, log10v(rng))};
            values.push_back(v);
            t = float_to_rgbe(v[0], v[1], v[2]);
        }
    const Image img = image::parse_hdr(encode_hdr(rows), "float.hdr");
    const char* names[3] = {"R", "G", "B"};
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float m = std::max(values[i][0], std::max(values[i][1], values[i][2]));
        for (int c = 0; c < 3; ++c)
            ASSERT_LE(std::fabs(img.values(names[c])[i] - values[i][std::size_t(c)]), m / 256.0f)
                << i << " " << names[c];
    }
}

TEST(Hdr, HeaderVariantsAreAccepted) {
    const auto rows = test_rows(16, 2);
    for (const std::string header :
         {"#?RGBE\n\n", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=2.0\nGAMMA=1.0\n\n",
          "#?RADIANCE\r\nSOFTWARE=test\r\n\r\n", "#?RADIANCE\n# no FORMAT line at all\n\n"})
        expect_decodes_to(image::parse_hdr(encode_hdr(rows, {}, header), "h.hdr"), rows);
}

TEST(Hdr, BadHeadersNameTheByte) {
    EXPECT_NE(parse_error(bytes_of("#?RADIANC\n\n-Y 1 +X 1\n")).find("test.hdr: byte 0: not a Radiance HDR"),
              std::string::npos);
    EXPECT_NE(parse_error(bytes_of("\x76\x2f\x31\x01 an exr")).find("byte 0"), std::string::npos);
    EXPECT_NE(parse_error({}).find("byte 0: not a Radiance HDR"), std::string::npos);
    EXPECT_NE(parse_error(bytes_of("#?RADIANCE")).find("byte 10: file ends inside the first line"), std::string::npos);
    // "#?RADIANCE\n" is 11 bytes.
    EXPECT_NE(parse_error(bytes_of("#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n"))
                  .find("byte 11: FORMAT=32-bit_rle_xyze: XYZE files are not supported"),
              std::string::npos);
    EXPECT_NE(parse_error(bytes_of("#?RADIANCE\nFORMAT=jpeg\n\n-Y 1 +X 1\n")).find("byte 11: unknown FORMAT 'jpeg'"),
              std::string::npos);
    EXPECT_NE(parse_error(bytes_of("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n")).find("byte 34: file ends inside the header"),
              std::string::npos);
    // The resolution line starts at byte 12.
    const std::string top = "#?RADIANCE\n\n";
    EXPECT_NE(parse_error(bytes_of(top + "+Y 2 +X 2\n" + std::string(16, 'x')))
                  .find("byte 12: resolution line '+Y 2 +X 2': only '-Y height +X width'"),
              std::string::npos);
    EXPECT_NE(parse_error(bytes_of(top + "+X 2 -Y 2\n" + std::string(16, 'x'))).find("byte 12: resolution line"),
              std::string::npos);
    EXPECT_NE(parse_error(bytes_of(top + "-Y 2 +X\n")).find("byte 12: malformed resolution line"), std::string::npos);
    EXPECT_NE(parse_error(bytes_of(top + "-Y 2 +X 2 3\n")).find("byte 12: malformed"), std::string::npos);
    EXPECT_NE(parse_error(bytes_of(top + "-Y 0 +X 2\n")).find("byte 12: resolution line '-Y 0 +X 2': sizes must be positive"),
              std::string::npos);
    EXPECT_NE(parse_error(bytes_of(top + "-Y 2 +X 2")).find("file ends inside the resolution line"), std::string::npos);
    EXPECT_NE(parse_error(bytes_of(top + "-Y 100000 +X 100000\n")).find("byte 12: resolution line"),
              std::string::npos); // over kMaxHdrPixels
}

TEST(Hdr, AResolutionTheBytesCannotFillFailsBeforeAllocating) {
    // 20000 x 10000 RLE pixels need at least 10000 * (4 + 8 * 158) bytes; give it 16.
    const std::string head = "#?RADIANCE\n\n-Y 10000 +X 20000\n";
    const std::string msg = parse_error(bytes_of(head + std::string(16, '\x02')));
    EXPECT_NE(msg.find("byte " + std::to_string(head.size()) + ": 20000x10000 pixels need at least 12680000 bytes"),
              std::string::npos)
        << msg;
}

TEST(Hdr, TruncatedAndOverflowingScanlinesNameTheByte) {
    // Flat rows cut short: the up-front size check already knows.
    const auto narrow = encode_hdr(test_rows(4, 3), {false, false, false});
    const std::size_t data = narrow.size() - 3 * 16;
    const std::vector<std::byte> cut_flat(narrow.begin(), narrow.begin() + std::ptrdiff_t(data + 37));
    EXPECT_NE(parse_error(cut_flat).find("byte " + std::to_string(data) +
                                         ": 4x3 pixels need at least 48 bytes of scanlines, the file has 37"),
              std::string::npos)
        << parse_error(cut_flat);

    // Run-length rows cut inside row 2: the error names the row and a byte inside it.
    const auto rows = test_rows(300, 4);
    const auto whole = encode_hdr(rows);
    std::vector<std::byte> first_two, row2, row3;
    append_rle_row(first_two, rows[0]);
    append_rle_row(first_two, rows[1]);
    append_rle_row(row2, rows[2]);
    append_rle_row(row3, rows[3]);
    const std::size_t header = whole.size() - first_two.size() - row2.size() - row3.size();
    const std::size_t row2_at = header + first_two.size();
    const std::size_t cut = row2_at + row2.size() / 2;
    const std::string msg = parse_error(std::vector<std::byte>(whole.begin(), whole.begin() + std::ptrdiff_t(cut)));
    const auto at = msg.find("byte ");
    ASSERT_NE(at, std::string::npos) << msg;
    const std::size_t byte = std::stoul(msg.substr(at + 5));
    EXPECT_GE(byte, row2_at) << msg;
    EXPECT_LE(byte, cut) << msg;
    EXPECT_NE(msg.find(": file ends inside scanline 2 (truncated)"), std::string::npos) << msg;

    // 8 wide, run-length: hand-made rows.
    const std::string head = "#?RADIANCE\n\n-Y 1 +X 8\n";
    const std::size_t d = head.size();
    auto rle = [&](std::vector<uint8_t> body, std::size_t pad_to = 40) {
        std::vector<std::byte> b = bytes_of(head);
        for (uint8_t v : body) b.push_back(std::byte(v));
        b.resize(std::max(b.size(), d + pad_to), std::byte{0}); // pass the size check
        return b;
    };
    EXPECT_NE(parse_error(rle({2, 2, 0, 8, 128 + 9, 1})).find("byte " + std::to_string(d + 4) +
                                                              ": scanline 0: a run of 9 overflows the 8-pixel row at pixel 0"),
              std::string::npos);
    EXPECT_NE(parse_error(rle({2, 2, 0, 8, 128 + 5, 1, 4, 1, 2, 3, 4})).find("byte " + std::to_string(d + 6) +
                                                                           ": scanline 0: a literal of 4 overflows the 8-pixel row at pixel 5"),
              std::string::npos);
    EXPECT_NE(parse_error(rle({2, 2, 0, 9})).find("byte " + std::to_string(d) +
                                                  ": scanline 0 is run-length encoded for width 9, the image is 8 wide"),
              std::string::npos);
    // Component 0 complete, component 1's literal of 8 has only 2 bytes.
    EXPECT_NE(parse_error(rle({2, 2, 0, 8, 8, 1, 2, 3, 4, 5, 6, 7, 8, 8, 1, 2}, 0))
                  .find("byte " + std::to_string(d + 14) + ": file ends inside scanline 0"),
              std::string::npos);
}

TEST(Hdr, ReadHdrReadsFilesAndNamesMissingOnes) {
    ScratchDir dir;
    const auto rows = test_rows(40, 3);
    const auto bytes = encode_hdr(rows);
    std::ofstream(dir / "sky.hdr", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    expect_decodes_to(image::read_hdr(dir / "sky.hdr"), rows);
    EXPECT_NE(message_of([&] { image::read_hdr(dir / "none.hdr"); }).find("none.hdr: no such file"),
              std::string::npos);
}

} // namespace
} // namespace fg::test
