#include "viewer/display_image.h"

#include "image/tone_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fg::viewer {
namespace {

struct Rgb {
    float r, g, b; // display values in [0, 1], already encoded
};

Rgb heat(float t) {
    // black -> blue -> red -> yellow, piecewise linear in thirds.
    const Rgb stops[] = {{0, 0, 0}, {0.1f, 0.2f, 1.0f}, {1.0f, 0.1f, 0.1f}, {1.0f, 1.0f, 0.2f}};
    t = std::clamp(t, 0.0f, 1.0f) * 3.0f;
    const int i = std::min(int(t), 2);
    const float f = t - float(i);
    const Rgb& a = stops[i];
    const Rgb& b = stops[i + 1];
    return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

Rgb hashed(uint32_t id) {
    uint32_t h = id * 0x9e3779b1u;
    h ^= h >> 15;
    h *= 0x85ebca77u;
    h ^= h >> 13;
    return {0.25f + 0.75f * float(h & 0xff) / 255.0f, 0.25f + 0.75f * float((h >> 8) & 0xff) / 255.0f,
            0.25f + 0.75f * float((h >> 16) & 0xff) / 255.0f};
}

uint8_t code(float display) { return uint8_t(std::lround(std::clamp(display, 0.0f, 1.0f) * 255.0f)); }

} // namespace

uint32_t max_cache_points(const render::Frame& frame) {
    uint32_t m = 0;
    for (const gpu::PixelOut& p : frame.pixels) m = std::max(m, p.cache_points);
    return m;
}

std::vector<uint32_t> display_pixels(const render::Frame& frame, Shown shown, uint32_t width,
                                     uint32_t height, bool bgra) {
    float near = std::numeric_limits<float>::infinity(), far = 0.0f;
    if (shown == Shown::Depth)
        for (const gpu::PixelOut& p : frame.pixels)
            if (std::isfinite(p.depth)) {
                near = std::min(near, p.depth);
                far = std::max(far, p.depth);
            }
    const float top = float(std::max(max_cache_points(frame), 1u));
    const image::ToneMap tm;

    std::vector<uint32_t> out(std::size_t(width) * height);
    for (uint32_t y = 0; y < height; ++y) {
        const uint32_t sy = uint32_t(uint64_t(y) * frame.height / height);
        for (uint32_t x = 0; x < width; ++x) {
            const uint32_t sx = uint32_t(uint64_t(x) * frame.width / width);
            const gpu::PixelOut& p = frame.pixels[std::size_t(sy) * frame.width + sx];
            uint8_t r = 0, g = 0, b = 0;
            auto tone = [&](float lr, float lg, float lb) {
                r = image::tone_map_to_srgb8(lr, tm);
                g = image::tone_map_to_srgb8(lg, tm);
                b = image::tone_map_to_srgb8(lb, tm);
            };
            auto show = [&](Rgb c) {
                r = code(c.r);
                g = code(c.g);
                b = code(c.b);
            };
            switch (shown) {
            case Shown::Beauty: tone(p.beauty.r, p.beauty.g, p.beauty.b); break;
            case Shown::Diffuse: tone(p.diffuse.r, p.diffuse.g, p.diffuse.b); break;
            case Shown::Specular: tone(p.specular.r, p.specular.g, p.specular.b); break;
            case Shown::Coverage: tone(p.beauty.a, p.beauty.a, p.beauty.a); break;
            case Shown::Depth: {
                if (!std::isfinite(p.depth)) break;
                const float t = far > near ? (p.depth - near) / (far - near) : 0.0f;
                const float v = 1.0f - 0.8f * t; // the farthest hit stays visible against black
                show({v, v, v});
                break;
            }
            case Shown::StrandId:
                if (p.strand != 0xffffffffu) show(hashed(p.strand));
                break;
            case Shown::CachePoints:
                if (p.cache_points) show(heat(float(p.cache_points) / top));
                break;
            }
            if (bgra) std::swap(r, b);
            out[std::size_t(y) * width + x] =
                uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | 0xff000000u;
        }
    }
    return out;
}

} // namespace fg::viewer
