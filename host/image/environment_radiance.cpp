#include "image/environment_radiance.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fg::image {

glm::dvec2 direction_to_uv(glm::dvec3 d) {
    using std::numbers::pi;
    // atan2(0, 0) is 0 or pi depending on the zeros' signs: pin the poles to u = 0.5.
    double u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + std::atan2(d.x, -d.z) / (2.0 * pi);
    if (u >= 1.0) u -= 1.0;
    const double v = std::atan2(std::sqrt(d.x * d.x + d.z * d.z), d.y) / pi;
    return {u, v};
}

glm::dvec3 uv_to_direction(glm::dvec2 uv) {
    using std::numbers::pi;
    const double theta = pi * uv.y;
    const double phi = 2.0 * pi * (uv.x - 0.5);
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::dvec3 rotate_y(glm::dvec3 d, double degrees) {
    const double a = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    return {c * d.x + s * d.z, d.y, -s * d.x + c * d.z};
}

glm::dvec3 sky_radiance(const SkyColors& sky, double y) {
    const double t = std::clamp(std::fabs(y), 0.0, 1.0);
    const double s = t * t * (3.0 - 2.0 * t);
    const glm::dvec3 far = y >= 0.0 ? glm::dvec3(sky.zenith) : glm::dvec3(sky.ground);
    return glm::mix(glm::dvec3(sky.horizon), far, s);
}

glm::dvec3 map_radiance(const Environment& env, glm::dvec2 uv) {
    const int w = env.width, h = env.height;
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return glm::dvec3(0.0); // no int(NaN)
    const double x = (uv.x - std::floor(uv.x)) * w - 0.5;
    const double y = uv.y * h - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    int i0 = static_cast<int>(x0);
    int i1 = i0 + 1;
    if (i0 < 0) i0 += w;
    if (i1 >= w) i1 -= w;
    i0 = std::clamp(i0, 0, w - 1);
    i1 = std::clamp(i1, 0, w - 1);
    const int j0 = std::clamp(static_cast<int>(y0), 0, h - 1);
    const int j1 = std::clamp(static_cast<int>(y0) + 1, 0, h - 1);
    const auto texel = [&](int i, int j) {
        return glm::dvec3(env.texels[std::size_t(j) * std::size_t(w) + std::size_t(i)]);
    };
    const glm::dvec3 top = glm::mix(texel(i0, j0), texel(i1, j0), fx);
    const glm::dvec3 bottom = glm::mix(texel(i0, j1), texel(i1, j1), fx);
    return glm::mix(top, bottom, fy);
}

glm::dvec3 environment_radiance(const Environment& env, glm::dvec3 dir) {
    glm::dvec3 radiance{0.0};
    switch (env.kind) {
    case EnvironmentKind::Constant: radiance = glm::dvec3(env.constant); break;
    case EnvironmentKind::Sky: radiance = sky_radiance(env.sky, glm::normalize(dir).y); break;
    case EnvironmentKind::Map:
        radiance = map_radiance(env, direction_to_uv(rotate_y(dir, -double(env.rotation_degrees))));
        break;
    }
    return radiance * double(env.intensity);
}

} // namespace fg::image
