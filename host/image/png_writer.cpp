#include "image/png_writer.h"

#include "core/error.h"
#include "image/atomic_file.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace fg::image {

namespace {

// 8-bit sRGB, `channels` 3 (RGB) or 4 (RGBA), interleaved, row-major.
void write_png_pixels(const std::filesystem::path& path, int width, int height, std::size_t channels,
                      const std::vector<uint8_t>& pixels) {
    AtomicFile out(path);
    // libpng's simplified API keeps its setjmp/longjmp inside; failure is a return value.
    png_image png;
    std::memset(&png, 0, sizeof(png));
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(width);
    png.height = static_cast<png_uint_32>(height);
    png.format = channels == 4 ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB; // 8-bit sRGB; libpng tags it as sRGB
    const int ok = png_image_write_to_file(&png, out.temp_path().c_str(), 0, pixels.data(),
                                           static_cast<png_int_32>(std::size_t(width) * channels), nullptr);
    const std::string message = png.message;
    png_image_free(&png);
    if (!ok) throw InputError(path.string() + ": cannot write: libpng: " + message);
    out.commit();
}

} // namespace

void write_png_rgb8(const std::filesystem::path& path, int width, int height,
                    const std::vector<uint8_t>& rgb) {
    if (width <= 0 || height <= 0 || rgb.size() != std::size_t(width) * std::size_t(height) * 3)
        throw std::invalid_argument("write_png_rgb8: " + path.string() + ": need 3 * width * height bytes");
    write_png_pixels(path, width, height, 3, rgb);
}

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
    const std::string prefix = options.layer.empty() ? "" : options.layer + ".";
    const std::vector<float>& r = image.values(prefix + "R");
    const std::vector<float>& g = image.values(prefix + "G");
    const std::vector<float>& b = image.values(prefix + "B");
    const std::vector<float>* a = options.keep_alpha ? &image.values("A") : nullptr;

    const std::size_t channels = a ? 4 : 3;
    std::vector<uint8_t> pixels(image.pixel_count() * channels);
    for (std::size_t i = 0; i < image.pixel_count(); ++i) {
        uint8_t* p = &pixels[i * channels];
        float scale = 1.0f;
        if (a) {
            const float alpha = std::isnan((*a)[i]) ? 0.0f : std::clamp((*a)[i], 0.0f, 1.0f);
            scale = alpha > 0.0f ? 1.0f / alpha : 0.0f;
            p[3] = static_cast<uint8_t>(std::lround(alpha * 255.0f));
        }
        p[0] = tone_map_to_srgb8(r[i] * scale, options.tone);
        p[1] = tone_map_to_srgb8(g[i] * scale, options.tone);
        p[2] = tone_map_to_srgb8(b[i] * scale, options.tone);
    }

    write_png_pixels(path, image.width, image.height, channels, pixels);
}

} // namespace fg::image
