#pragma once
// Double-precision reference of the raised-triangular xi1 distribution (docs/model.md 1.4):
// p(x) = 4/9 (5/2 - |x - 1/2|) on [0, 1], sampled by the sketch's inverse CDF. GLSL:
// shaders/lib/raised_triangular.glsl.

namespace fg::model {

double raised_triangular_pdf(double x);   // 0 outside [0, 1]
double raised_triangular_cdf(double x);   // (8x + 2x^2) / 9 below 1/2, 1 - F(1 - x) above
double raised_triangular_warp(double xi); // sqrt((8 + 9 xi)/2) - 2 | 3 - sqrt((17 - 9 xi)/2)

} // namespace fg::model
