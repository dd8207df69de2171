#pragma once
// Means of images, for comparisons against a noisy converged reference (tools/bench's truth):
// - mean_of: the per-sample mean of several renders of one image, an estimate whose noise is
//   that of one render over sqrt(count) when they are independent (--random-rays and not);
// - block_mean: each k x k block of pixels averaged into one, so a comparison at the coarser
//   resolution sees the bias of an image and 1/k of the per-pixel noise of independent pixels.
//   With a mask channel (hairCoverage), a block is the mean of its fully covered pixels only
//   (mask >= 1) and its mask is 1 when it has any, else 0: the comparison stays one over fully
//   covered hair pixels, and thin hair (a strip a few pixels wide) keeps its blocks.
// Only Half and Float channels are kept (ids have no mean).
#include "image/image.h"

#include <string>
#include <vector>

namespace fg::image {

// fg::InputError when the images differ in size or in their non-id channels (`names` name the
// images in the message, one per image).
Image mean_of(const std::vector<Image>& images, const std::vector<std::string>& names);

// fg::InputError unless k >= 1 divides both sides, or when `mask` is named and missing
// (`name` names the image in the message).
Image block_mean(const Image& image, int k, const std::string& name, const std::string& mask = "");

} // namespace fg::image
