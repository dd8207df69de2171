// The golden-image suite: every case of tests/golden/goldens.json renders through the CLI and
// must match its golden within the case's thresholds. A failure leaves the render, a FLIP heat
// map and a side-by-side PNG in <build>/golden-failures/ and names them.
//
// With FURGATHER_UPDATE_GOLDENS=1 (tools/update-goldens, never a normal run) each case writes
// its golden instead and prints how far the new image is from the old one.
#include "golden/golden_cases.h"

#include "scratch_dir.h"
#include "image/exr_reader.h"
#include "image/exr_writer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace fg::test {
namespace {

namespace fs = std::filesystem;

bool updating() {
    const char* v = std::getenv("FURGATHER_UPDATE_GOLDENS");
    return v && std::strcmp(v, "1") == 0;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesItsGolden) {
    const GoldenCase& c = GetParam();
    ASSERT_TRUE(c.load_error.empty()) << c.load_error;
    ScratchDir dir;
    const fs::path out = dir / "render.exr";
    const std::string failed = render_case(c, out);
    ASSERT_TRUE(failed.empty()) << failed;
    const image::Image render = image::read_exr(out);
    const image::Image actual = golden_channels(render, c);

    if (updating()) {
        std::string change = "new golden";
        if (fs::exists(golden_path(c))) {
            try {
                change = describe(measure(actual, image::read_exr(golden_path(c)), c));
            } catch (const std::exception& e) {
                change = std::string("the old golden does not compare: ") + e.what();
            }
        }
        image::write_exr(golden_path(c), actual);
        std::cout << "updated " << golden_path(c).string() << " (" << fs::file_size(golden_path(c))
                  << " bytes): against the old one " << change << "\n";
        return;
    }

    ASSERT_TRUE(fs::exists(golden_path(c)))
        << golden_path(c) << " is missing: tools/update-goldens writes it";
    const image::Image golden = image::read_exr(golden_path(c));
    const GoldenMetrics m = measure(actual, golden, c);
    const std::vector<std::string> broken = broken_thresholds(m, c.thresholds);
    std::cout << c.name << ": " << describe(m) << "\n";
    if (broken.empty()) return;
    std::string why;
    for (const std::string& b : broken) why += "  " + b + "\n";
    ADD_FAILURE() << c.name << " differs from " << golden_path(c).string() << ":\n" << why
                  << "render: furgather render " << render_args(c) << "\n"
                  << "images of the difference:\n" << write_failure_images(c, render, golden, m);
}

INSTANTIATE_TEST_SUITE_P(Cases, Golden, ::testing::ValuesIn(load_golden_cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& i) { return i.param.name; });

} // namespace
} // namespace fg::test
