// compare_images' mask channel: only pixels at or above the mask in both images count.
#include "core/error.h"
#include "image/compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fg::test {
namespace {

TEST(CompareMask, OnlyPixelsCoveredInBothImagesCount) {
    image::Image a(3, 1), b(3, 1);
    for (image::Image* im : {&a, &b}) {
        im->add("R", image::SampleType::Float);
        im->add("hairCoverage", image::SampleType::Half);
    }
    a.values("R") = {1.0f, 2.0f, 9.0f};
    b.values("R") = {1.0f, 1.0f, 1.0f};
    a.values("hairCoverage") = {1.0f, 1.0f, 0.5f};
    b.values("hairCoverage") = {1.0f, 1.0f, 1.0f};
    image::CompareOptions o;
    o.channels = {"R"};
    o.mask_channel = "hairCoverage";
    const auto r = image::compare_images(a, b, o);
    EXPECT_EQ(r.pixels, 2u); // the third pixel is not fully covered in a
    EXPECT_DOUBLE_EQ(r.max_error, 1.0);
    EXPECT_DOUBLE_EQ(r.relative_rmse, std::sqrt(1.0 / 2.0));
    o.mask_channel = "nope";
    EXPECT_THROW(image::compare_images(a, b, o), InputError);
}

} // namespace
} // namespace fg::test
