#include "model/raised_triangular_ref.h"

#include <algorithm>
#include <cmath>

namespace fg::model {

double raised_triangular_pdf(double x) {
    return (x >= 0.0 && x <= 1.0) ? (4.0 / 9.0) * (2.5 - std::abs(x - 0.5)) : 0.0;
}

double raised_triangular_cdf(double x) {
    const double c = std::clamp(x, 0.0, 1.0);
    const double a = std::min(c, 1.0 - c);
    const double f = (8.0 * a + 2.0 * a * a) / 9.0;
    return c <= 0.5 ? f : 1.0 - f;
}

double raised_triangular_warp(double xi) {
    const double u = std::clamp(xi, 0.0, 1.0);
    if (u <= 0.5)
        return std::sqrt((8.0 + 9.0 * u) / 2.0) - 2.0;
    return 3.0 - std::sqrt((17.0 - 9.0 * u) / 2.0);
}

} // namespace fg::model
