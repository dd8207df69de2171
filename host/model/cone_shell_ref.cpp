#include "model/cone_shell_ref.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fg::model {

ConeShell make_cone_shell(double th_min, double th_max) {
    constexpr double pi = std::numbers::pi;
    ConeShell s;
    s.th_min = th_min > 0.0 ? std::min(th_min, pi) : 0.0;
    s.th_max = th_max > s.th_min ? std::min(th_max, pi) : s.th_min;
    s.th_mid = 0.5 * (s.th_min + s.th_max);
    s.h = 0.5 * (s.th_max - s.th_min);
    s.cos_mid = std::cos(s.th_mid);
    s.sin_mid = std::sin(s.th_mid);
    s.dcos = std::max(0.0, 2.0 * std::max(0.0, s.sin_mid) * std::sin(s.h));
    s.thin = s.h <= double(gpu::kConeShellThinHalfWidth);
    return s;
}

double theta_of(glm::dvec3 w) {
    return std::atan2(std::hypot(w.x, w.y), w.z);
}

ConeShell specular_cone_shell(glm::dvec3 view_local, double shift, double half_width) {
    const double mid = std::numbers::pi - theta_of(view_local) + shift;
    const double hw = std::max(half_width, 0.0);
    return make_cone_shell(mid - hw, mid + hw);
}

double solid_angle(const ConeShell& s) {
    return 2.0 * std::numbers::pi * s.dcos;
}

// Literally the sketch's three equations, in double (the GLSL evaluates them through 1 - z and
// 1 + z for float precision; this independent form is accurate to ~1e-10 rad even there).
glm::dvec3 cone_shell_direction(const ConeShell& s, double xi1, double xi2) {
    const double u = std::clamp(xi1, 0.0, 1.0);
    const double z = std::cos(s.th_max) + u * s.dcos;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double a = 2.0 * std::numbers::pi * xi2;
    return {r * std::cos(a), r * std::sin(a), std::clamp(z, -1.0, 1.0)};
}

double phi_of(const ConeShell& s, glm::dvec3 w) {
    return theta_of(w) - s.th_mid;
}

double diffuse_weight(const ConeShell& s, glm::dvec3 w) {
    if (s.thin)
        return 1.0;
    return std::max(0.0, std::cos(phi_of(s, w)));
}

double specular_weight(const ConeShell& s, glm::dvec3 w) {
    if (s.thin)
        return 1.0;
    const double phi = phi_of(s, w);
    return std::max(0.0, std::cos(phi)) * std::max(0.0, 1.0 - std::abs(phi) / s.h);
}

double lobe_weight(const ConeShell& s, Lobe lobe, glm::dvec3 w) {
    return lobe == Lobe::Specular ? specular_weight(s, w) : diffuse_weight(s, w);
}

double lobe_mean_weight(const ConeShell& s, Lobe lobe) {
    if (s.thin)
        return 1.0;
    const double sh = std::sin(s.h);
    if (lobe == Lobe::Specular)
        return (s.h * s.h + sh * sh) / (4.0 * s.h * sh);
    return (s.h + sh * std::cos(s.h)) / (2.0 * sh);
}

double lobe_integral(const ConeShell& s, Lobe lobe) {
    if (s.h <= 0.0)
        return 0.0;
    const double sh = std::sin(s.h);
    const double sm = std::max(0.0, s.sin_mid);
    if (lobe == Lobe::Specular)
        return std::numbers::pi * sm * (s.h + sh * sh / s.h);
    return 2.0 * std::numbers::pi * sm * (s.h + sh * std::cos(s.h));
}

double solid_angle_pdf(const ConeShell& s, double pdf_xi1) {
    const double omega = solid_angle(s);
    return omega > 0.0 ? pdf_xi1 / omega : 0.0;
}

double sample_weight(const ConeShell& s, Lobe lobe, glm::dvec3 w, double pdf_xi1) {
    if (s.thin)
        return 1.0;
    return lobe_weight(s, lobe, w) / (lobe_mean_weight(s, lobe) * pdf_xi1);
}

} // namespace fg::model
