// Image comparison metrics on images small enough to work out by hand.
#include "core/error.h"
#include "image/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fg::test {
namespace {

using image::Image;
using image::SampleType;

Image make(const std::vector<float>& r, const std::vector<float>& a = {}) {
    Image img(int(r.size()), 1);
    img.add("R", SampleType::Half).values = r;
    if (!a.empty()) img.add("A", SampleType::Half).values = a;
    return img;
}

image::CompareOptions only_r(double threshold = 0.0, bool mask = false) {
    image::CompareOptions o;
    o.channels = {"R"};
    o.threshold = threshold;
    o.mask_alpha = mask;
    return o;
}

TEST(Compare, MetricsByHand) {
    // a - b = (0, 1, -2, 0.5); sum d^2 = 5.25, sum b^2 = 1 + 4 + 9 + 16 = 30.
    const Image b = make({1, 2, 3, 4});
    const Image a = make({1, 3, 1, 4.5f});
    const auto r = image::compare_images(a, b, only_r(0.75));
    EXPECT_DOUBLE_EQ(r.relative_rmse, std::sqrt(5.25 / 30.0));
    EXPECT_DOUBLE_EQ(r.mean_abs_error, 3.5 / 4.0);
    EXPECT_DOUBLE_EQ(r.max_error, 2.0);
    EXPECT_DOUBLE_EQ(r.fraction_over_threshold, 0.5); // 1 and 2 exceed 0.75, 0.5 does not
    EXPECT_EQ(r.pixels, 4u);
    const auto same = image::compare_images(b, b, only_r());
    EXPECT_EQ(same.relative_rmse, 0.0);
    EXPECT_EQ(same.max_error, 0.0);
    EXPECT_EQ(same.fraction_over_threshold, 0.0);
}

TEST(Compare, MaskAlphaKeepsPixelsEitherImageCovers) {
    // Pixel 0 empty in both (ignored, despite its huge difference), 1 only in a, 2 only in b.
    const Image a = make({100, 1, 0}, {0, 1, 0});
    const Image b = make({0, 0, 2}, {0, 0, 1});
    const auto r = image::compare_images(a, b, only_r(0.0, true));
    EXPECT_EQ(r.pixels, 2u);
    EXPECT_DOUBLE_EQ(r.max_error, 2.0);
    EXPECT_DOUBLE_EQ(r.mean_abs_error, 1.5);
    EXPECT_DOUBLE_EQ(r.relative_rmse, std::sqrt(5.0 / 4.0));
}

TEST(Compare, NanAndInfinities) {
    const float inf = std::numeric_limits<float>::infinity();
    const Image b = make({inf, 1, 1});
    const auto equal_inf = image::compare_images(make({inf, 1, 1}), b, only_r());
    EXPECT_EQ(equal_inf.max_error, 0.0); // Z = +inf where nothing was hit, in both
    const auto nan = image::compare_images(make({inf, std::nanf(""), 1}), b, only_r(1e30));
    EXPECT_TRUE(std::isinf(nan.max_error));
    EXPECT_NEAR(nan.fraction_over_threshold, 1.0 / 3.0, 1e-12);
    const auto zero_ref = image::compare_images(make({1}), make({0}), only_r());
    EXPECT_TRUE(std::isinf(zero_ref.relative_rmse));
}

TEST(Compare, MismatchesAreInputErrors) {
    EXPECT_THROW(image::compare_images(make({1, 2}), make({1}), only_r()), InputError);
    EXPECT_THROW(image::compare_images(make({1}), make({1})), InputError); // no G, B
    EXPECT_THROW(image::compare_images(make({1}), make({1}), only_r(0, true)), InputError); // no A
    Image ids(1, 1);
    ids.add("id", SampleType::Uint);
    image::CompareOptions o;
    o.channels = {"id"};
    EXPECT_THROW(image::compare_images(ids, ids, o), InputError);
}

} // namespace
} // namespace fg::test
