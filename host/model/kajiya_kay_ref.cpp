#include "model/kajiya_kay_ref.h"

#include "model/cone_shell_ref.h"

#include <cmath>
#include <numbers>

namespace fg::model {

double kajiya_kay_diffuse_weight(glm::dvec3 w) {
    return std::sin(theta_of(w));
}

double kajiya_kay_specular_weight(glm::dvec3 w, glm::dvec3 view_local, double exponent) {
    const double theta_r = std::numbers::pi - theta_of(view_local);
    const double c = std::cos(theta_of(w) - theta_r);
    return c > 0.0 ? std::pow(c, exponent) : 0.0;
}

double kajiya_kay_diffuse_mean() {
    return 0.25 * std::numbers::pi;
}

glm::dvec3 kajiya_kay_sample(double xi1, double xi2) {
    return cone_shell_direction(make_cone_shell(0.0, std::numbers::pi), xi1, xi2);
}

double kajiya_kay_pdf() {
    return 0.25 / std::numbers::pi;
}

} // namespace fg::model
