// The environment on the host: the direction <-> (u, v) convention pinned by literal
// directions, bilinear filtering continuous across the u seam, rotation, the sky's shape,
// sanitization, and the statistics the renderer relies on (max bounds every lookup, mean).
#include "core/error.h"
#include "hdr_encoder.h"
#include "image/environment.h"
#include "image/environment_radiance.h"
#include "image/exr_writer.h"
#include "image/image.h"
#include "scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>

namespace fg::test {
namespace {

using image::Environment;
using image::Image;
using image::SampleType;

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

Image rgb_image(int w, int h, const std::function<glm::vec3(int, int)>& f) {
    Image img(w, h);
    auto& r = img.add("R", SampleType::Float).values;
    auto& g = img.add("G", SampleType::Float).values;
    auto& b = img.add("B", SampleType::Float).values;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec3 c = f(x, y);
            r[img.index(x, y)] = c.x;
            g[img.index(x, y)] = c.y;
            b[img.index(x, y)] = c.z;
        }
    return img;
}

// Texel (i, j) holds (i, j, 0): a lookup returns the bilinear texel coordinates it landed on.
Environment ramp(float rotation = 0.0f) {
    return image::map_environment(rgb_image(8, 4, [](int i, int j) { return glm::vec3(float(i), float(j), 0.0f); }),
                                  "ramp", 1.0f, rotation);
}

Environment random_map(int w, int h, uint32_t seed, float intensity = 1.0f, float rotation = 0.0f) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    return image::map_environment(rgb_image(w, h, [&](int, int) { return glm::vec3(u(rng), u(rng), u(rng)); }),
                                  "random", intensity, rotation);
}

void expect_near3(glm::dvec3 a, glm::dvec3 b, double tol, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(Environment, LiteralDirectionsLandWhereTheConventionSays) {
    // 8 x 4 texels: x = u * 8 - 0.5, y = v * 4 - 0.5. Tolerance: double rounding only.
    const Environment env = ramp();
    const auto at = [&](glm::dvec3 d) { return image::environment_radiance(env, d); };
    expect_near3(at({0, 0, -1}), {3.5, 1.5, 0}, 1e-12, "-z: the map's centre");
    expect_near3(at({1, 0, 0}), {5.5, 1.5, 0}, 1e-12, "+x: u = 0.75");
    expect_near3(at({-1, 0, 0}), {1.5, 1.5, 0}, 1e-12, "-x: u = 0.25");
    expect_near3(at({0, 1, 0}), {3.5, 0.0, 0}, 1e-12, "+y: row 0, clamped");
    expect_near3(at({0, -1, 0}), {3.5, 3.0, 0}, 1e-12, "-y: last row, clamped");
    expect_near3(at({0, 1, -1}), {3.5, 0.5, 0}, 1e-12, "45 degrees up: v = 0.25");
    // +z is the seam, u = 0 = 1: halfway between the last column (7) and the first (0).
    expect_near3(at({0, 0, 1}), {3.5, 1.5, 0}, 1e-12, "+z");
    expect_near3(at({-0.0, 0, 1}), {3.5, 1.5, 0}, 1e-12, "+z, negative zero x");
    // Length does not matter.
    expect_near3(at({0, 0, -7}), {3.5, 1.5, 0}, 1e-12, "-z, long");
}

TEST(Environment, OneBrightTexelIsSeenInItsDirection) {
    // Texel (12, 2) of 16 x 8: centre u = 12.5 / 16, v = 2.5 / 8, so theta = 0.98175 and
    // phi = 2 pi (u - 0.5) = 1.76715: direction (sin t sin p, cos t, -sin t cos p), worked out
    // by hand to 4 digits.
    Image img = rgb_image(16, 8, [](int i, int j) { return i == 12 && j == 2 ? glm::vec3(100, 50, 25) : glm::vec3(0); });
    const Environment env = image::map_environment(img, "bright");
    const glm::dvec3 d{0.8155, 0.5556, 0.1622};
    // 4-digit rounding moves the direction by < 1e-4 rad, about 3e-4 texels: >= 99.9 remains.
    EXPECT_GE(image::environment_radiance(env, d).x, 99.9);
    // The exact centre gives the texel exactly, and the inverse mapping agrees.
    const glm::dvec3 centre = image::uv_to_direction({12.5 / 16, 2.5 / 8});
    expect_near3(centre, glm::normalize(d), 1e-4, "centre");
    expect_near3(image::environment_radiance(env, centre), {100, 50, 25}, 1e-9, "at the centre");
    // Everything more than 1.5 texels of angle away sees nothing of it.
    std::mt19937 rng(3);
    std::normal_distribution<double> n;
    const double texel_angle = std::numbers::pi / 8; // rows are pi / 8 apart
    for (int k = 0; k < 20000; ++k) {
        const glm::dvec3 r = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
        const double angle = std::acos(std::clamp(glm::dot(r, centre), -1.0, 1.0));
        if (angle > 1.5 * texel_angle) {
            ASSERT_EQ(image::environment_radiance(env, r).x, 0.0) << k;
        }
    }
}

TEST(Environment, BilinearIsContinuousAcrossTheSeam) {
    const Environment env = random_map(32, 16, 5);
    for (double y : {-0.9, -0.3, 0.0, 0.2, 0.77}) {
        const double eps = 1e-7;
        const double z = std::sqrt(1.0 - y * y - eps * eps);
        const glm::dvec3 left = image::environment_radiance(env, {-eps, y, z});
        const glm::dvec3 right = image::environment_radiance(env, {eps, y, z});
        // Texels are in [0, 1]: the value moves at most 1 per texel, and eps rad is
        // eps * 32 / (2 pi) < 1e-6 texels. A seam bug would jump by ~0.3 on average.
        expect_near3(left, right, 1e-5, "seam at y = " + std::to_string(y));
        // At the seam: the mean of the last and first column at this height.
        const double v = std::acos(y) / std::numbers::pi;
        const double row = v * 16 - 0.5;
        const int j0 = std::clamp(int(std::floor(row)), 0, 15), j1 = std::clamp(int(std::floor(row)) + 1, 0, 15);
        const double fy = row - std::floor(row);
        const auto t = [&](int i, int j) { return glm::dvec3(env.texels[std::size_t(j * 32 + i)]); };
        const glm::dvec3 expected =
            glm::mix(0.5 * (t(31, j0) + t(0, j0)), 0.5 * (t(31, j1) + t(0, j1)), fy);
        expect_near3(image::environment_radiance(env, {0, y, z}), expected, 1e-6, "on the seam");
    }
}

TEST(Environment, RotationTurnsTheMapAboutY) {
    // A feature seen at d without rotation is seen at R_y(rotation) d.
    const Environment plain = random_map(24, 12, 9);
    Environment turned = random_map(24, 12, 9, 1.0f, 90.0f);
    std::mt19937 rng(4);
    std::normal_distribution<double> n;
    for (int k = 0; k < 1000; ++k) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
        expect_near3(image::environment_radiance(turned, image::rotate_y(d, 90.0)),
                     image::environment_radiance(plain, d), 1e-9, std::to_string(k));
    }
    // Literally: +90 degrees turns -z into -x, so the map's centre (R = 3.5) is now at -x and
    // -z shows what +x showed (R = 5.5).
    const Environment r = ramp(90.0f);
    expect_near3(image::environment_radiance(r, {-1, 0, 0}), {3.5, 1.5, 0}, 1e-9, "-x");
    expect_near3(image::environment_radiance(r, {0, 0, -1}), {5.5, 1.5, 0}, 1e-9, "-z");
    expect_near3(image::rotate_y({1, 0, 0}, 90.0), {0, 0, -1}, 1e-15, "R_y(90) x");
}

TEST(Environment, SkyIsASmoothGradient) {
    image::SkyColors c;
    c.zenith = {0.1f, 0.2f, 0.9f};
    c.horizon = {1.0f, 0.9f, 0.8f};
    c.ground = {0.2f, 0.1f, 0.0f};
    const Environment sky = image::sky_environment(c, 2.0f);
    const auto at = [&](glm::dvec3 d) { return image::environment_radiance(sky, d); };
    expect_near3(at({0, 5, 0}), 2.0 * glm::dvec3(c.zenith), 1e-7, "zenith");
    expect_near3(at({0, -1, 0}), 2.0 * glm::dvec3(c.ground), 1e-7, "nadir");
    expect_near3(at({1, 0, 0}), 2.0 * glm::dvec3(c.horizon), 1e-7, "horizon");
    // Halfway up (y = 0.5) smoothstep is 0.5.
    expect_near3(at({std::sqrt(0.75), 0.5, 0}), glm::dvec3(c.horizon) + glm::dvec3(c.zenith), 1e-7, "y = 0.5");
    // No seam at the horizon: zero slope on both sides.
    expect_near3(at({1, 1e-4, 0}), at({1, -1e-4, 0}), 1e-6, "across the horizon");
    // The mean (uniform in y over the sphere) matches a numerical integral.
    glm::dvec3 sum{0.0};
    const int n = 200000;
    for (int k = 0; k < n; ++k) sum += image::sky_radiance(c, -1.0 + 2.0 * (k + 0.5) / n);
    expect_near3(glm::dvec3(sky.mean_radiance()), 2.0 * sum / double(n), 1e-5, "mean");
    expect_near3(glm::dvec3(sky.max_radiance()), {2.0, 1.8, 1.8}, 1e-7, "max");
    EXPECT_FALSE(sky.is_constant);
    EXPECT_TRUE(image::sky_environment({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}).is_constant);
}

TEST(Environment, ConstantIsConstant) {
    const Environment env = image::constant_environment({0.5f, 0.25f, 1.0f}, 4.0f);
    expect_near3(image::environment_radiance(env, {0.3, -2, 1}), {2, 1, 4}, 0, "any direction");
    EXPECT_TRUE(env.is_constant);
    expect_near3(glm::dvec3(env.mean_radiance()), {2, 1, 4}, 0, "mean");
}

TEST(Environment, SanitizationReplacesAndCountsBadTexels) {
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<glm::vec3> texels = {{std::nanf(""), 0.5f, 0.5f}, {inf, 0.5f, 0.5f}, {0.5f, -1.0f, 0.5f},
                                           {0.5f, 0.5f, 1e30f},         {-inf, -inf, 0.5f}, {0.5f, 0.5f, 0.5f},
                                           {0.0f, 0.0f, 0.0f},           {1e6f, 0.5f, 0.5f}};
    const Environment env = image::map_environment(
        rgb_image(4, 2, [&](int i, int j) { return texels[std::size_t(j * 4 + i)]; }), "sky.exr");
    EXPECT_EQ(env.replaced_texels, 5u); // 1e6 itself is allowed
    ASSERT_EQ(env.warnings.size(), 1u);
    EXPECT_EQ(env.warnings[0].find("warning: sky.exr: 5 texels were NaN/Inf/negative/huge and were replaced"), 0u)
        << env.warnings[0];
    EXPECT_EQ(env.texels[0], glm::vec4(0.0f, 0.5f, 0.5f, 1.0f));
    EXPECT_EQ(env.texels[1], glm::vec4(1e6f, 0.5f, 0.5f, 1.0f));
    EXPECT_EQ(env.texels[2], glm::vec4(0.5f, 0.0f, 0.5f, 1.0f));
    EXPECT_EQ(env.texels[3], glm::vec4(0.5f, 0.5f, 1e6f, 1.0f));
    EXPECT_EQ(env.texels[4], glm::vec4(0.0f, 0.0f, 0.5f, 1.0f));
    EXPECT_EQ(env.max_texel, glm::vec3(1e6f, 0.5f, 1e6f));
    EXPECT_TRUE(image::map_environment(rgb_image(2, 2, [](int, int) { return glm::vec3(1); }), "ok").warnings.empty());
}

TEST(Environment, MapStatistics) {
    // Top row of 4 lit: its band [0, pi/4] is (1 - cos(pi/4)) / 2 = 0.1464466 of the sphere.
    const Environment top = image::map_environment(
        rgb_image(3, 4, [](int, int j) { return j == 0 ? glm::vec3(1, 2, 3) : glm::vec3(0); }), "top", 2.0f);
    expect_near3(glm::dvec3(top.mean_radiance()), 2.0 * 0.1464466 * glm::dvec3(1, 2, 3), 1e-6, "mean");
    EXPECT_EQ(top.max_radiance(), glm::vec3(2, 4, 6));
    EXPECT_FALSE(top.is_constant);
    const Environment flat = image::map_environment(rgb_image(5, 3, [](int, int) { return glm::vec3(0.25f); }), "flat");
    EXPECT_TRUE(flat.is_constant);
    EXPECT_EQ(flat.mean_radiance(), glm::vec3(0.25f));

    // Every lookup is bounded by max_radiance (the renderer's stress tests rely on it).
    const Environment env = random_map(20, 10, 1, 3.0f, 33.0f);
    std::mt19937 rng(8);
    std::normal_distribution<double> n;
    for (int k = 0; k < 5000; ++k) {
        const glm::dvec3 l = image::environment_radiance(env, {n(rng), n(rng), n(rng)});
        for (int c = 0; c < 3; ++c) ASSERT_LE(l[c], double(env.max_radiance()[c]) * (1 + 1e-12)) << k;
    }
}

TEST(Environment, BadParametersAndFilesAreInputErrors) {
    EXPECT_NE(message_of([] { image::constant_environment({1, 1, 1}, -1.0f); }).find("intensity must be in [0, 1e+06], got -1"),
              std::string::npos);
    // Past the documented ranges a lookup could overflow float once summed over rays: colour and
    // intensity are refused like a scene file's (NaN too), never passed on to the GPU.
    EXPECT_NE(message_of([] { image::constant_environment({1, 1, 1}, 2e6f); }).find("intensity must be in [0, 1e+06], got 2e+06"),
              std::string::npos);
    EXPECT_NE(message_of([] { image::constant_environment({1, 1, 1}, std::nanf("")); }).find("intensity"),
              std::string::npos);
    EXPECT_NE(message_of([] { image::constant_environment({1e30f, 1, 1}); }).find("colour must be in [0, 1e+06], got (1e+30, 1, 1)"),
              std::string::npos);
    EXPECT_NE(message_of([] { image::sky_environment({{1, 1, std::numeric_limits<float>::infinity()}, {1, 1, 1}, {1, 1, 1}}); }).find("zenith"),
              std::string::npos);
    EXPECT_NO_THROW(image::constant_environment({1e6f, 0, 1}, 1e6f));
    EXPECT_NE(message_of([] { image::sky_environment({{1, 1, 1}, {1, -1, 1}, {1, 1, 1}}); }).find("horizon"),
              std::string::npos);
    const Image rgb = rgb_image(2, 1, [](int, int) { return glm::vec3(1); });
    EXPECT_NE(message_of([&] { image::map_environment(rgb, "m.exr", 1.0f, std::nanf("")); }).find("m.exr: environment rotation"),
              std::string::npos);
    Image depth(2, 1);
    depth.add("Z", SampleType::Float);
    EXPECT_NE(message_of([&] { image::map_environment(depth, "z.exr"); }).find("z.exr: no R, G, B channels for an environment map (channels: Z)"),
              std::string::npos);

    ScratchDir dir;
    EXPECT_NE(message_of([&] { image::load_environment(dir / "none.exr"); }).find("none.exr: no such file"),
              std::string::npos);
    std::ofstream(dir / "text.hdr") << "hello";
    EXPECT_NE(message_of([&] { image::load_environment(dir / "text.hdr"); }).find("not an environment map"),
              std::string::npos);
}

TEST(Environment, LoadsOpenExrAndRadianceFiles) {
    ScratchDir dir;
    Image exr = rgb_image(6, 3, [](int i, int j) { return glm::vec3(float(i), float(j), 0.5f); });
    image::write_exr(dir / "sky.exr", exr); // float channels: exact
    const Environment from_exr = image::load_environment(dir / "sky.exr", 1.5f, 10.0f);
    EXPECT_EQ(from_exr.kind, image::EnvironmentKind::Map);
    EXPECT_EQ(from_exr.width, 6);
    EXPECT_EQ(from_exr.texels[std::size_t(2 * 6 + 4)], glm::vec4(4, 2, 0.5f, 1));
    EXPECT_EQ(from_exr.intensity, 1.5f);
    EXPECT_EQ(from_exr.rotation_degrees, 10.0f);

    const std::vector<std::vector<Rgbe>> rows(2, std::vector<Rgbe>(10, Rgbe{128, 64, 32, 129}));
    const auto bytes = encode_hdr(rows);
    std::ofstream(dir / "sky.hdr", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    const Environment from_hdr = image::load_environment(dir / "sky.hdr");
    // (128.5, 64.5, 32.5) * 2^(129 - 136)
    EXPECT_EQ(from_hdr.texels[7], glm::vec4(128.5f / 128, 64.5f / 128, 32.5f / 128, 1));
    EXPECT_TRUE(from_hdr.is_constant);
}

} // namespace
} // namespace fg::test
