#include "scene/stable_math.h"

namespace fg::scene {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;
// pi/2 split in two so that x - k * pi/2 keeps its precision for k up to about 1e6.
constexpr double kHalfPiHi = 1.5707963267341256;
constexpr double kHalfPiLo = 6.077100506506192e-11;

// Taylor series on |r| <= pi/4, to r^17 for sin and r^18 for cos: the first omitted terms,
// (pi/4)^19 / 19! and (pi/4)^20 / 20!, are below 1e-19.
double sin_poly(double r) {
    // 1/(2k+1)! for k = 8 down to 1.
    constexpr double c[] = {1.0 / 355687428096000.0, 1.0 / 1307674368000.0, 1.0 / 6227020800.0,
                            1.0 / 39916800.0,        1.0 / 362880.0,        1.0 / 5040.0,
                            1.0 / 120.0,             1.0 / 6.0};
    const double r2 = r * r;
    double t = c[0];
    for (int i = 1; i < 8; ++i) t = c[i] - r2 * t;
    return r - r * r2 * t;
}

double cos_poly(double r) {
    // 1/(2k)! for k = 9 down to 1.
    constexpr double c[] = {1.0 / 6402373705728000.0, 1.0 / 20922789888000.0, 1.0 / 87178291200.0,
                            1.0 / 479001600.0,        1.0 / 3628800.0,        1.0 / 40320.0,
                            1.0 / 720.0,              1.0 / 24.0,             1.0 / 2.0};
    const double r2 = r * r;
    double t = c[0];
    for (int i = 1; i < 9; ++i) t = c[i] - r2 * t;
    return 1.0 - r2 * t;
}

} // namespace

SinCos stable_sincos(double x) {
    // Round to the nearest quadrant without std::round (its result is exact anyway).
    const double q = x / kHalfPi;
    const long long k = static_cast<long long>(q >= 0 ? q + 0.5 : q - 0.5);
    const double kd = static_cast<double>(k);
    const double r = (x - kd * kHalfPiHi) - kd * kHalfPiLo;
    const double s = sin_poly(r), c = cos_poly(r);
    switch (static_cast<int>(k & 3)) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
    }
}

} // namespace fg::scene
