// The goldens are reproducible bit for bit on lavapipe: one case rendered three times, with
// LP_NUM_THREADS 1, 2 and 2 again, gives identical EXR samples in every channel (beauty, AOVs,
// depth and strand ids). docs/testing.md says why nothing in the passes depends on timing.
#include "golden/golden_cases.h"

#include "scratch_dir.h"
#include "image/exr_reader.h"

#include <gtest/gtest.h>

#include <cstring>

namespace fg::test {
namespace {

namespace fs = std::filesystem;

// The first sample where two renders differ, or "" when they are the same bit for bit.
std::string first_difference(const image::Image& a, const image::Image& b) {
    if (a.width != b.width || a.height != b.height) return "sizes differ";
    if (a.channels.size() != b.channels.size()) return "channel lists differ";
    for (const image::Channel& ca : a.channels) {
        const image::Channel* cb = b.find(ca.name);
        if (!cb) return "channel " + ca.name + " is missing";
        if (ca.ids != cb->ids) return "channel " + ca.name + " (ids) differs";
        for (std::size_t i = 0; i < ca.values.size(); ++i)
            if (std::memcmp(&ca.values[i], &cb->values[i], sizeof(float)) != 0)
                return "channel " + ca.name + " differs first at pixel " + std::to_string(i) + ": " +
                       std::to_string(ca.values[i]) + " vs " + std::to_string(cb->values[i]);
    }
    return "";
}

// The cache-mode furball: it runs every pass (visibility, request, compact, gather, resolve
// with skin shading) and its compaction order does vary with thread timing.
TEST(GoldenDeterminism, SameBitsAcrossRunsAndThreadCounts) {
    GoldenCase furball;
    for (const GoldenCase& c : load_golden_cases())
        if (c.name == "furball_cache") furball = c;
    ASSERT_EQ(furball.name, "furball_cache") << "goldens.json lost its furball_cache case";
    ScratchDir dir;
    const char* runs[] = {"1", "2", "2"};
    std::vector<image::Image> images;
    for (std::size_t i = 0; i < 3; ++i) {
        const fs::path out = dir / ("run" + std::to_string(i) + ".exr");
        const std::string failed = render_case(furball, out, std::string("env LP_NUM_THREADS=") + runs[i]);
        ASSERT_TRUE(failed.empty()) << failed;
        images.push_back(image::read_exr(out));
    }
    EXPECT_EQ(first_difference(images[0], images[1]), "") << "LP_NUM_THREADS 1 against 2";
    EXPECT_EQ(first_difference(images[1], images[2]), "") << "two runs with LP_NUM_THREADS 2";
}

} // namespace
} // namespace fg::test
