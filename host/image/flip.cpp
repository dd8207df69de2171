#include "image/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fg::image {
namespace {

using Vec3 = std::array<double, 3>;

constexpr double kPi = std::numbers::pi;
// The paper's constants (section 4).
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95;
constexpr double kFeatureWidthDeg = 0.082, kQf = 0.5;

// Contrast sensitivity of one opponent channel as a sum of two Gaussians in the spatial domain
// (the paper's equation 2): a1 sqrt(pi / b1) exp(-pi^2 x^2 / b1) + the same with a2, b2, x in
// degrees.
struct Csf {
    double a1, b1, a2, b2;
};
constexpr Csf kCsfAchromatic{1.0, 0.0047, 0.0, 1e-5};
constexpr Csf kCsfRedGreen{1.0, 0.0053, 0.0, 1e-5};
constexpr Csf kCsfBlueYellow{34.1, 0.04, 13.5, 0.025};

// sRGB primaries, D65 white (IEC 61966-2-1).
constexpr double kRgbToXyz[3][3] = {{0.4124564, 0.3575761, 0.1804375},
                                    {0.2126729, 0.7151522, 0.0721750},
                                    {0.0193339, 0.1191920, 0.9503041}};

Vec3 mul(const double m[3][3], const Vec3& v) {
    return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
            m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// The inverse of kRgbToXyz, by cofactors, so the round trip is exact to rounding.
struct XyzToRgb {
    double m[3][3];
    XyzToRgb() {
        const auto& a = kRgbToXyz;
        const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
                m[r][c] = (a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]) / det;
            }
    }
};
const XyzToRgb kXyzToRgb;

// The reference white: XYZ of linear RGB (1, 1, 1).
const Vec3 kWhite = mul(kRgbToXyz, {1.0, 1.0, 1.0});

double srgb_decode(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// YCxCz: CIELAB without the cube root (linear in XYZ), the space the CSFs filter in.
Vec3 linear_rgb_to_ycxcz(const Vec3& rgb) {
    const Vec3 xyz = mul(kRgbToXyz, rgb);
    const double x = xyz[0] / kWhite[0], y = xyz[1] / kWhite[1], z = xyz[2] / kWhite[2];
    return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Vec3 ycxcz_to_linear_rgb(const Vec3& v) {
    const double y = (v[0] + 16.0) / 116.0;
    const double x = y + v[1] / 500.0, z = y - v[2] / 200.0;
    return mul(kXyzToRgb.m, {x * kWhite[0], y * kWhite[1], z * kWhite[2]});
}

// CIELAB of linear RGB with the Hunt adjustment (a and b scaled by L / 100: colour differences
// matter less in the dark).
Vec3 hunt_lab(const Vec3& rgb) {
    const Vec3 xyz = mul(kRgbToXyz, rgb);
    constexpr double d = 6.0 / 29.0;
    auto f = [&](double t) { return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0; };
    const double fx = f(xyz[0] / kWhite[0]), fy = f(xyz[1] / kWhite[1]), fz = f(xyz[2] / kWhite[2]);
    const double l = 116.0 * fy - 16.0;
    return {l, 0.01 * l * 500.0 * (fx - fy), 0.01 * l * 200.0 * (fy - fz)};
}

double hyab(const Vec3& p, const Vec3& q) {
    return std::fabs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

// A square kernel of side 2 r + 1, row-major.
struct Kernel {
    int radius = 0;
    std::vector<double> w;
    double at(int dx, int dy) const { return w[std::size_t((dy + radius) * (2 * radius + 1) + dx + radius)]; }
};

// Convolution with edge clamping: out(x, y) = sum k(dx, dy) in(x + dx, y + dy).
std::vector<double> convolve(const std::vector<double>& in, int width, int height, const Kernel& k) {
    std::vector<double> out(in.size(), 0.0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double sum = 0.0;
            for (int dy = -k.radius; dy <= k.radius; ++dy) {
                const int sy = std::clamp(y + dy, 0, height - 1);
                for (int dx = -k.radius; dx <= k.radius; ++dx) {
                    const int sx = std::clamp(x + dx, 0, width - 1);
                    sum += k.at(dx, dy) * in[std::size_t(sy) * std::size_t(width) + std::size_t(sx)];
                }
            }
            out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = sum;
        }
    return out;
}

// The CSF kernels share one radius: three standard deviations of the widest Gaussian
// (sigma^2 = b / (2 pi^2) degrees^2), each normalized to sum 1.
std::array<Kernel, 3> csf_kernels(double ppd) {
    const Csf csfs[3] = {kCsfAchromatic, kCsfRedGreen, kCsfBlueYellow};
    double b_max = 0.0;
    for (const Csf& c : csfs) b_max = std::max({b_max, c.b1, c.b2});
    const int radius = int(std::ceil(3.0 * std::sqrt(b_max / (2.0 * kPi * kPi)) * ppd));
    std::array<Kernel, 3> ks;
    for (int i = 0; i < 3; ++i) {
        const Csf& c = csfs[i];
        Kernel& k = ks[std::size_t(i)];
        k.radius = radius;
        double sum = 0.0;
        for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx) {
                const double r2 = (dx * dx + dy * dy) / (ppd * ppd);
                auto g = [&](double a, double b) { return a * std::sqrt(kPi / b) * std::exp(-kPi * kPi * r2 / b); };
                k.w.push_back(g(c.a1, c.b1) + g(c.a2, c.b2));
                sum += k.w.back();
            }
        for (double& v : k.w) v /= sum;
    }
    return ks;
}

// Edge (first derivative of a Gaussian along x) and point (second derivative) detectors, sigma
// = w / 2 degrees, positive and negative lobes each normalized to sum +1 and -1. The y kernels
// are the transposes.
struct FeatureKernels {
    Kernel edge_x, edge_y, point_x, point_y;
};

FeatureKernels feature_kernels(double ppd) {
    const double sigma = 0.5 * kFeatureWidthDeg * ppd;
    const int radius = int(std::ceil(3.0 * sigma));
    Kernel edge, point;
    edge.radius = point.radius = radius;
    double edge_pos = 0.0, edge_neg = 0.0, point_pos = 0.0, point_neg = 0.0;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const double g = std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
            const double e = -dx * g, p = (dx * dx / (sigma * sigma) - 1.0) * g;
            edge.w.push_back(e);
            point.w.push_back(p);
            (e > 0 ? edge_pos : edge_neg) += std::fabs(e);
            (p > 0 ? point_pos : point_neg) += std::fabs(p);
        }
    for (double& v : edge.w) v /= v > 0 ? edge_pos : edge_neg;
    for (double& v : point.w) v /= v > 0 ? point_pos : point_neg;
    auto transpose = [](const Kernel& k) {
        Kernel t = k;
        const int n = 2 * k.radius + 1;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) t.w[std::size_t(x * n + y)] = k.w[std::size_t(y * n + x)];
        return t;
    };
    return {edge, transpose(edge), point, transpose(point)};
}

// Hunt-adjusted CIELAB of the CSF-filtered image, per pixel.
std::vector<Vec3> filtered_lab(const SrgbImage& img, const std::array<Kernel, 3>& csf) {
    const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
    std::array<std::vector<double>, 3> opp;
    for (auto& c : opp) c.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 v = linear_rgb_to_ycxcz({srgb_decode(img.rgb[3 * i]), srgb_decode(img.rgb[3 * i + 1]),
                                            srgb_decode(img.rgb[3 * i + 2])});
        for (std::size_t c = 0; c < 3; ++c) opp[c][i] = v[c];
    }
    for (std::size_t c = 0; c < 3; ++c) opp[c] = convolve(opp[c], img.width, img.height, csf[c]);
    std::vector<Vec3> lab(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vec3 rgb = ycxcz_to_linear_rgb({opp[0][i], opp[1][i], opp[2][i]});
        for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
        lab[i] = hunt_lab(rgb);
    }
    return lab;
}

// Edge and point magnitudes of the luminance (Y / Y_white, in [0, 1]).
void features(const SrgbImage& img, const FeatureKernels& k, std::vector<double>& edge,
              std::vector<double>& point) {
    const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
    std::vector<double> lum(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 xyz = mul(kRgbToXyz, {srgb_decode(img.rgb[3 * i]), srgb_decode(img.rgb[3 * i + 1]),
                                         srgb_decode(img.rgb[3 * i + 2])});
        lum[i] = xyz[1] / kWhite[1];
    }
    const auto ex = convolve(lum, img.width, img.height, k.edge_x);
    const auto ey = convolve(lum, img.width, img.height, k.edge_y);
    const auto px = convolve(lum, img.width, img.height, k.point_x);
    const auto py = convolve(lum, img.width, img.height, k.point_y);
    edge.resize(n);
    point.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        edge[i] = std::hypot(ex[i], ey[i]);
        point[i] = std::hypot(px[i], py[i]);
    }
}

} // namespace

double flip_pixels_per_degree(double distance_m, double width_px, double width_m) {
    return distance_m * (width_px / width_m) * kPi / 180.0;
}

double flip_default_ppd() { return flip_pixels_per_degree(0.7, 3840.0, 0.7); }

SrgbImage preview_srgb(const Image& image, const ToneMap& tone) {
    const std::vector<float>* planes[3] = {&image.values("R"), &image.values("G"), &image.values("B")};
    SrgbImage out{image.width, image.height, std::vector<float>(image.pixel_count() * 3)};
    for (std::size_t i = 0; i < image.pixel_count(); ++i)
        for (std::size_t c = 0; c < 3; ++c) out.rgb[3 * i + c] = float(tone_map_to_srgb((*planes[c])[i], tone));
    return out;
}

std::vector<float> flip_map(const SrgbImage& test, const SrgbImage& reference, double ppd) {
    if (test.width != reference.width || test.height != reference.height)
        throw std::invalid_argument("flip_map: the images differ in size");
    const std::size_t n = std::size_t(test.width) * std::size_t(test.height);
    if (test.rgb.size() != 3 * n || reference.rgb.size() != 3 * n)
        throw std::invalid_argument("flip_map: an image's rgb does not hold 3 * width * height values");
    const auto csf = csf_kernels(ppd);
    const auto lab_t = filtered_lab(test, csf), lab_r = filtered_lab(reference, csf);
    const FeatureKernels fk = feature_kernels(ppd);
    std::vector<double> edge_t, point_t, edge_r, point_r;
    features(test, fk, edge_t, point_t);
    features(reference, fk, edge_r, point_r);

    // The largest colour difference, green against blue, maps to 1.
    const double cmax = std::pow(hyab(hunt_lab({0.0, 1.0, 0.0}), hunt_lab({0.0, 0.0, 1.0})), kQc);
    const double knee = kPc * cmax;
    std::vector<float> map(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double d = std::pow(hyab(lab_t[i], lab_r[i]), kQc);
        const double de_c = d < knee ? kPt / knee * d : kPt + (d - knee) / (cmax - knee) * (1.0 - kPt);
        const double df = std::max(std::fabs(edge_t[i] - edge_r[i]), std::fabs(point_t[i] - point_r[i]));
        const double de_f = std::pow(df / std::sqrt(2.0), kQf);
        map[i] = float(std::pow(de_c, 1.0 - de_f));
    }
    return map;
}

double flip_mean(const std::vector<float>& map) {
    if (map.empty()) return 0.0;
    double sum = 0.0;
    for (float v : map) sum += v;
    return sum / double(map.size());
}

} // namespace fg::image
