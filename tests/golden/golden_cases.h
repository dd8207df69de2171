#pragma once
// The golden-image suite's data (tests/golden/goldens.json) and its one comparison: a case
// renders through the furgather CLI at about 160x120, and its chosen channels must match
// tests/golden/<name>.exr within the case's thresholds on relative RMSE, max error, the
// fraction of pixels over an error, and the LDR-FLIP mean of the previews. docs/testing.md
// explains the thresholds; tools/update-goldens rewrites the goldens.
#include "image/compare.h"
#include "image/image.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace fg::test {

struct GoldenThresholds {
    double relative_rmse = 0.0;
    double max_error = 0.0;
    double over_error = 0.0;    // a pixel is "over" when its largest channel error exceeds this
    double over_fraction = 0.0; // ... and at most this fraction of the pixels may be
    double flip_mean = 0.0;
};

struct GoldenCase {
    std::string name;
    std::string scene; // relative to the source tree; empty: the built-in furball
    std::string args;  // render flags after the data file's common ones
    std::vector<std::string> channels;
    GoldenThresholds thresholds;
    std::string load_error; // the data file could not be read: the test reports this
};

// GoogleTest prints a parameter with this (ctest's list would show the struct's bytes).
inline void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

struct GoldenMetrics {
    image::CompareResult compare;
    double flip_mean = 0.0;
    std::vector<float> flip_map;
};

// Every case of the data file, or one case holding load_error.
std::vector<GoldenCase> load_golden_cases();
std::filesystem::path golden_dir();             // <source>/tests/golden
std::filesystem::path golden_path(const GoldenCase& c);
std::filesystem::path golden_failure_dir();     // <build>/golden-failures

// The furgather render arguments of a case, without -o (shell words).
std::string render_args(const GoldenCase& c);
// Renders the case through the CLI into `out` (a full EXR); "" on success, else the output.
std::string render_case(const GoldenCase& c, const std::filesystem::path& out,
                        const std::string& env_prefix = "");

// The golden's channels of a render, as the golden stores them.
image::Image golden_channels(const image::Image& render, const GoldenCase& c);
GoldenMetrics measure(const image::Image& actual, const image::Image& golden, const GoldenCase& c);
// The thresholds a result breaks, one line each; empty when it passes.
std::vector<std::string> broken_thresholds(const GoldenMetrics& m, const GoldenThresholds& t);
std::string describe(const GoldenMetrics& m);

// Writes <case>.actual.exr, <case>.heatmap.png and <case>.side_by_side.png into
// golden_failure_dir(); returns their paths, one a line.
std::string write_failure_images(const GoldenCase& c, const image::Image& actual_render,
                                 const image::Image& golden, const GoldenMetrics& m);

} // namespace fg::test
