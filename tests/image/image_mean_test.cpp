// Means of images (image/image_mean.h) and `furgather diff` against several references and in
// blocks: the numbers are worked out by hand from small images.
#include "cli_run.h"
#include "core/error.h"
#include "image/exr_writer.h"
#include "image/image_mean.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

namespace fg::test {
namespace {

image::Image rgb_coverage(int w, int h, std::vector<float> r, std::vector<float> coverage) {
    image::Image im(w, h);
    im.add("R", image::SampleType::Float).values = r;
    im.add("G", image::SampleType::Float).values = r;
    im.add("B", image::SampleType::Float).values = r;
    im.add("hairCoverage", image::SampleType::Half).values = coverage;
    im.add("id", image::SampleType::Uint).ids.assign(std::size_t(w) * std::size_t(h), 7u);
    return im;
}

TEST(ImageMean, MeanOfRendersIsPerSampleAndDropsIds) {
    const auto a = rgb_coverage(2, 1, {1.0f, 3.0f}, {1.0f, 1.0f});
    const auto b = rgb_coverage(2, 1, {2.0f, 6.0f}, {1.0f, 0.0f});
    const image::Image m = image::mean_of({a, b}, {"a", "b"});
    EXPECT_EQ(m.values("R"), (std::vector<float>{1.5f, 4.5f}));
    EXPECT_EQ(m.values("hairCoverage"), (std::vector<float>{1.0f, 0.5f}));
    EXPECT_EQ(m.find("id"), nullptr);
    const auto small = rgb_coverage(1, 1, {1.0f}, {1.0f});
    EXPECT_THROW(image::mean_of({a, small}, {"a", "small"}), InputError);
}

TEST(ImageMean, BlocksAverageAllPixelsOrTheFullyCoveredOnes) {
    // 4x2 in 2x2 blocks: left block all covered, right block one pixel half covered; unmasked,
    // the coverage averages like any channel.
    const auto im = rgb_coverage(4, 2, {1, 2, 5, 5, 3, 6, 5, 9}, {1, 1, 1, 1, 1, 1, 0.5f, 1});
    const image::Image b = image::block_mean(im, 2, "im");
    ASSERT_EQ(b.width, 2);
    ASSERT_EQ(b.height, 1);
    EXPECT_EQ(b.values("R"), (std::vector<float>{3.0f, 6.0f}));
    EXPECT_EQ(b.values("hairCoverage")[0], 1.0f);
    EXPECT_LT(b.values("hairCoverage")[1], 1.0f);
    EXPECT_THROW(image::block_mean(im, 3, "im"), InputError); // 3 does not tile 4x2
    EXPECT_THROW(image::block_mean(im, 0, "im"), InputError);
    // Masked: the right block is the mean of its three fully covered pixels, (5 + 5 + 9) / 3,
    // and counts as covered; a block with none is uncovered.
    const image::Image m = image::block_mean(im, 2, "im", "hairCoverage");
    EXPECT_EQ(m.values("R")[0], 3.0f);
    EXPECT_FLOAT_EQ(m.values("R")[1], 19.0f / 3.0f);
    EXPECT_EQ(m.values("hairCoverage"), (std::vector<float>{1.0f, 1.0f}));
    const auto bare = rgb_coverage(2, 2, {1, 2, 3, 4}, {0, 0.5f, 0, 0});
    const image::Image mb = image::block_mean(bare, 2, "bare", "hairCoverage");
    EXPECT_EQ(mb.values("hairCoverage")[0], 0.0f);
    EXPECT_EQ(mb.values("R")[0], 2.5f); // the plain mean, for the preview FLIP looks at
    EXPECT_THROW(image::block_mean(im, 2, "im", "nope"), InputError);
}

TEST(ImageMean, DiffAgainstTheMeanOfReferencesInBlocks) {
    ScratchDir dir;
    // The image is 2 everywhere; the references 1 and 3 per pixel alternately, in opposite
    // phase: their mean is 2 (no error); one alone is off by 1 in every sample, relative RMSE
    // sqrt(1 / mean(1, 9)) = 1/sqrt(5); in 2x2 blocks one alone averages to 2 as well.
    const auto img = rgb_coverage(2, 2, {2, 2, 2, 2}, {1, 1, 1, 1});
    const auto r1 = rgb_coverage(2, 2, {1, 3, 3, 1}, {1, 1, 1, 1});
    const auto r2 = rgb_coverage(2, 2, {3, 1, 1, 3}, {1, 1, 1, 1});
    image::write_exr(dir / "img.exr", img);
    image::write_exr(dir / "r1.exr", r1);
    image::write_exr(dir / "r2.exr", r2);
    const std::string img_s = (dir / "img.exr").string(), r1_s = (dir / "r1.exr").string(),
                      r2_s = (dir / "r2.exr").string();
    const RunResult one = run_furgather("diff " + img_s + " " + r1_s + " --hair");
    ASSERT_EQ(one.exit_code, 0) << one.output;
    EXPECT_NE(one.output.find("relative RMSE 0.447214\n"), std::string::npos) << one.output; // 1/sqrt(5)
    const RunResult both = run_furgather("diff " + img_s + " " + r1_s + " " + r2_s + " --hair");
    ASSERT_EQ(both.exit_code, 0) << both.output;
    EXPECT_NE(both.output.find("relative RMSE 0\n"), std::string::npos) << both.output;
    const RunResult blocks = run_furgather("diff " + img_s + " " + r1_s + " --hair --block 2");
    ASSERT_EQ(blocks.exit_code, 0) << blocks.output;
    EXPECT_NE(blocks.output.find("relative RMSE 0\n"), std::string::npos) << blocks.output;
    EXPECT_NE(blocks.output.find("pixels 1\n"), std::string::npos) << blocks.output;
    const RunResult bad = run_furgather("diff " + img_s + " " + r1_s + " --block 3");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.output.find("do not tile 2x2"), std::string::npos) << bad.output;
    EXPECT_EQ(run_furgather("diff " + img_s + " " + r1_s + " --block x").exit_code, 2);
}

} // namespace
} // namespace fg::test
