// LDR-FLIP (image/flip.h). The authors' implementation is not available here, so these check
// hand-computed cases of the colour pipeline and properties of the whole: identical images give
// 0, uniform images reduce to the colour remap of one HyAB distance (no CSF blur or feature
// term can act on them), values stay in [0, 1], the metric is symmetric, grows with the
// perturbation, and the feature term sees a moved edge only near the edge.
#include "image/diff_images.h"
#include "image/flip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fg::image {
namespace {

SrgbImage uniform(int w, int h, float r, float g, float b) {
    SrgbImage img{w, h, {}};
    for (int i = 0; i < w * h; ++i) img.rgb.insert(img.rgb.end(), {r, g, b});
    return img;
}

// Smooth colour gradients with some texture: something for both pipelines to look at.
SrgbImage pattern(int w, int h) {
    SrgbImage img{w, h, {}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float s = 0.5f + 0.4f * std::sin(0.3f * float(x)) * std::cos(0.2f * float(y));
            img.rgb.insert(img.rgb.end(), {s, float(x) / float(w), float(y) / float(h)});
        }
    return img;
}

SrgbImage perturbed(const SrgbImage& a, float amplitude, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-amplitude, amplitude);
    SrgbImage b = a;
    for (float& v : b.rgb) v = std::clamp(v + u(rng), 0.0f, 1.0f);
    return b;
}

TEST(Flip, DefaultObserverIsAbout67PixelsPerDegree) {
    // 0.7 m * (3840 px / 0.7 m) * pi / 180 = 3840 pi / 180.
    EXPECT_NEAR(flip_default_ppd(), 67.0206, 1e-4);
}

TEST(Flip, IdenticalImagesGiveZero) {
    const SrgbImage a = pattern(48, 36);
    for (float v : flip_map(a, a, flip_default_ppd())) ASSERT_EQ(v, 0.0f);
}

// Uniform images: the normalized CSF kernels leave them unchanged and every edge and point
// response is 0, so FLIP is the colour remap of one HyAB distance, computed here by hand.
// Black (L* 0) against white (L* 100): HyAB 100. cmax = HyAB(green, blue)^0.7 with Hunt-adjusted
// green (87.735, -75.612, 72.977) and blue (32.297, 25.575, -34.836): 203.297^0.7 = 41.275.
// 100^0.7 = 25.119 is above the knee p_c cmax = 16.510, so
// FLIP = 0.95 + (25.119 - 16.510) / (41.275 - 16.510) * 0.05 = 0.96738.
TEST(Flip, BlackAgainstWhiteIsTheHandComputedRemap) {
    const auto map = flip_map(uniform(40, 30, 0, 0, 0), uniform(40, 30, 1, 1, 1), flip_default_ppd());
    for (float v : map) ASSERT_NEAR(v, 0.96738, 1e-4);
}

// sRGB grey 0.5 against 0.6: linear 0.21404 and 0.31855, L* 53.389 and 63.223 (a* = b* = 0),
// HyAB 9.8336, ^0.7 = 4.9536, below the knee: 0.95 / 16.510 * 4.9536 = 0.28502.
TEST(Flip, GreyStepIsTheHandComputedRemap) {
    const auto map = flip_map(uniform(40, 30, 0.5f, 0.5f, 0.5f), uniform(40, 30, 0.6f, 0.6f, 0.6f),
                              flip_default_ppd());
    for (float v : map) ASSERT_NEAR(v, 0.28502, 1e-4);
}

TEST(Flip, InRangeSymmetricAndGrowingWithThePerturbation) {
    const SrgbImage a = pattern(64, 48);
    double previous = 0.0;
    for (float amplitude : {0.01f, 0.05f, 0.2f, 0.6f}) {
        const SrgbImage b = perturbed(a, amplitude, 7);
        const auto ab = flip_map(a, b, flip_default_ppd()), ba = flip_map(b, a, flip_default_ppd());
        for (std::size_t i = 0; i < ab.size(); ++i) {
            ASSERT_GE(ab[i], 0.0f);
            ASSERT_LE(ab[i], 1.0f);
            ASSERT_NEAR(ab[i], ba[i], 1e-6) << "pixel " << i;
        }
        const double mean = flip_mean(ab);
        EXPECT_GT(mean, previous) << "amplitude " << amplitude;
        previous = mean;
    }
}

// A vertical black/white edge moved by one pixel: a large error on the two columns that changed
// colour, a feature-driven error next to them (the colours there are equal after the CSF blur
// only approximately), and exactly 0 beyond both kernels' reach.
TEST(Flip, MovedEdgeMattersOnlyNearTheEdge) {
    const int w = 64, h = 16;
    auto edge_at = [&](int x0) {
        SrgbImage img = uniform(w, h, 0, 0, 0);
        for (int y = 0; y < h; ++y)
            for (int x = x0; x < w; ++x)
                for (int c = 0; c < 3; ++c) img.rgb[std::size_t(3 * (y * w + x) + c)] = 1.0f;
        return img;
    };
    const auto map = flip_map(edge_at(32), edge_at(33), flip_default_ppd());
    const int reach = 11; // CSF radius ceil(3 sqrt(0.04 / (2 pi^2)) 67.02) = 10, features 9
    for (int y = 0; y < h; ++y) {
        EXPECT_GT(map[std::size_t(y * w + 32)], 0.5f);
        for (int x = 0; x < w; ++x)
            if (x < 32 - reach || x > 33 + reach) {
                EXPECT_EQ(map[std::size_t(y * w + x)], 0.0f) << x;
            }
    }
}

TEST(Flip, DifferentSizesAreRejected) {
    EXPECT_THROW(flip_map(uniform(4, 4, 0, 0, 0), uniform(4, 5, 0, 0, 0), 67.0), std::invalid_argument);
}

TEST(HeatMap, RunsFromMagmaBlackToPaleYellow) {
    EXPECT_EQ(heat_color(0.0f), (std::array<uint8_t, 3>{0, 0, 4}));
    EXPECT_EQ(heat_color(1.0f), (std::array<uint8_t, 3>{252, 253, 191}));
    EXPECT_EQ(heat_color(2.0f), heat_color(1.0f));
    EXPECT_EQ(heat_color(std::nanf("")), heat_color(1.0f));
    int previous = -1;
    for (int i = 0; i <= 100; ++i) {
        const auto c = heat_color(float(i) / 100.0f);
        const int brightness = c[0] + c[1] + c[2];
        EXPECT_GT(brightness, previous) << i;
        previous = brightness;
    }
}

} // namespace
} // namespace fg::image
