#include "image/diff_images.h"

#include "image/png_writer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fg::image {
namespace {

// magma at 0, 1/4, 1/2, 3/4 and 1 (8-bit sRGB), linear between the stops.
constexpr uint8_t kStops[5][3] = {{0, 0, 4}, {81, 18, 124}, {183, 55, 121}, {252, 137, 97}, {252, 253, 191}};

uint8_t to8(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

} // namespace

std::array<uint8_t, 3> heat_color(float error) {
    const float e = std::isnan(error) ? 1.0f : std::clamp(error, 0.0f, 1.0f);
    const float x = e * 4.0f;
    const int i = std::min(int(x), 3);
    const float t = x - float(i);
    std::array<uint8_t, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[std::size_t(k)] = static_cast<uint8_t>(std::lround((1.0f - t) * kStops[i][k] + t * kStops[i + 1][k]));
    return c;
}

void write_heat_map(const std::filesystem::path& path, int width, int height,
                    const std::vector<float>& error) {
    if (error.size() != std::size_t(width) * std::size_t(height))
        throw std::invalid_argument("write_heat_map: " + path.string() + ": need width * height values");
    std::vector<uint8_t> rgb;
    rgb.reserve(error.size() * 3);
    for (float e : error) {
        const auto c = heat_color(e);
        rgb.insert(rgb.end(), c.begin(), c.end());
    }
    write_png_rgb8(path, width, height, rgb);
}

void write_side_by_side(const std::filesystem::path& path, const SrgbImage& image,
                        const SrgbImage& reference, const std::vector<float>& error) {
    const int w = image.width, h = image.height, gap = 2;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    if (reference.width != w || reference.height != h || error.size() != n || image.rgb.size() != 3 * n ||
        reference.rgb.size() != 3 * n)
        throw std::invalid_argument("write_side_by_side: " + path.string() + ": the images differ in size");
    const int total = 3 * w + 2 * gap;
    std::vector<uint8_t> rgb(std::size_t(total) * std::size_t(h) * 3, 128);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t p = std::size_t(y) * std::size_t(w) + std::size_t(x);
            auto put = [&](int panel, std::array<uint8_t, 3> c) {
                const std::size_t o = (std::size_t(y) * std::size_t(total) + std::size_t(panel * (w + gap) + x)) * 3;
                std::copy(c.begin(), c.end(), rgb.begin() + std::ptrdiff_t(o));
            };
            put(0, {to8(image.rgb[3 * p]), to8(image.rgb[3 * p + 1]), to8(image.rgb[3 * p + 2])});
            put(1, {to8(reference.rgb[3 * p]), to8(reference.rgb[3 * p + 1]), to8(reference.rgb[3 * p + 2])});
            put(2, heat_color(error[p]));
        }
    write_png_rgb8(path, total, h, rgb);
}

} // namespace fg::image
