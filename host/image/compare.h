#pragma once
// Image comparison metrics for the renderer's tests and the (later) diff command. Over the
// selected channels c and pixels p, with a the image under test and b the reference:
//   relative RMSE  sqrt(sum (a - b)^2 / sum b^2)   (0 when both sums are 0; +inf when only
//                  the reference is all zero)
//   mean abs error sum |a - b| / (pixels * channels)
//   max error      max |a - b|
//   over threshold fraction of selected pixels whose largest |a - b| over the channels
//                  exceeds `threshold`
// A NaN sample in either image counts as an error of +inf (never as a match); equal infinities
// (Z where nothing was hit) match. Reference samples that are not finite add nothing to sum b^2.
#include "image/image.h"

#include <cstddef>
#include <string>
#include <vector>

namespace fg::image {

struct CompareOptions {
    std::vector<std::string> channels{"R", "G", "B"};
    // Only pixels where either image's A is > 0: hair renders are mostly background, which
    // would dilute every mean.
    bool mask_alpha = false;
    // Only pixels where this channel is >= mask_min in both images, e.g. "hairCoverage" with
    // 1 for the fully hair-covered pixels the renderer's error figures are quoted over.
    std::string mask_channel;
    float mask_min = 1.0f;
    double threshold = 0.0;
};

struct CompareResult {
    double relative_rmse = 0.0;
    double mean_abs_error = 0.0;
    double max_error = 0.0;
    double fraction_over_threshold = 0.0;
    double mean_a = 0.0, mean_b = 0.0; // over the selected (finite) samples: a bias shows here
    std::size_t pixels = 0; // selected pixels
};

// fg::InputError when the sizes differ or a channel (or A with mask_alpha) is missing or holds
// ids; `a_name` and `b_name` name the images in the message.
CompareResult compare_images(const Image& a, const Image& b, const CompareOptions& options = {},
                             const std::string& a_name = "image", const std::string& b_name = "reference");

} // namespace fg::image
