#pragma once
// LDR-FLIP (Andersson, Nilsson, Akenine-Moeller, Oskarsson, Astroem, Fairchild: "FLIP: A
// Difference Evaluator for Alternating Images", HPG 2020), written from the paper: a per-pixel
// perceived difference in [0, 1] between two sRGB-encoded images seen at `ppd` pixels per degree.
//   colour:  sRGB -> linear -> XYZ -> YCxCz, each channel blurred by its contrast sensitivity
//            function (sums of Gaussians), back to linear RGB clamped to [0, 1], CIELAB with the
//            Hunt adjustment (a, b scaled by L/100), HyAB distance, ^q_c, then the two-slope
//            remap through (p_c * cmax, p_t) so that green vs blue (cmax) maps to 1
//   feature: edges and points (first / second derivative of a Gaussian of width w) on the
//            luminance, the larger difference of their magnitudes, / sqrt 2, ^q_f
//   FLIP = dE_c ^ (1 - dE_f)
// Constants as in the paper: q_c 0.7, p_c 0.4, p_t 0.95, w 0.082 degrees, q_f 0.5. Image
// borders repeat the edge pixel. Not checked against the authors' implementation (none is
// available here); tests/image/flip_test.cpp checks properties and hand-computed cases.
#include "image/image.h"
#include "image/tone_map.h"

#include <vector>

namespace fg::image {

// Pixels per degree of visual angle for a monitor `width_m` wide showing `width_px` pixels
// seen from `distance_m`: distance * (width_px / width_m) * pi / 180.
double flip_pixels_per_degree(double distance_m, double width_px, double width_m);
// The paper's default observer: 0.7 m from a 0.7 m wide 3840-pixel monitor (about 67 ppd).
double flip_default_ppd();

// An sRGB-encoded RGB image, values in [0, 1], interleaved r, g, b, row-major.
struct SrgbImage {
    int width = 0;
    int height = 0;
    std::vector<float> rgb;
};

// The beauty R, G, B of a render as its PNG preview shows it (image/png_writer.h: the colour
// over black, `tone` then the sRGB curve), without the preview's rounding to 8 bits.
// Throws std::out_of_range (Image::values) when R, G or B is missing.
SrgbImage preview_srgb(const Image& image, const ToneMap& tone = {});

// Per-pixel FLIP of `test` against `reference` (the same size; std::invalid_argument if not).
std::vector<float> flip_map(const SrgbImage& test, const SrgbImage& reference, double ppd);

// The mean of a FLIP map (0 for an empty one).
double flip_mean(const std::vector<float>& map);

} // namespace fg::image
