// shaders/lib/environment.glsl on the device against its double-precision reference
// (image::environment_radiance), for every kind, through both the runtime-kind and the
// specialized-kind variants of tests/environment_eval.comp.
#include "environment_eval_layout.h"
#include "gpu.h"
#include "image/environment.h"
#include "image/environment_radiance.h"
#include "image/gpu_environment.h"
#include "image/image.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"
#include "vk/pipeline.h"
#include "vk/spirv_registry.h"

#include <cmath>
#include <random>
#include <vector>

namespace fg::test {
namespace {

using image::Environment;

class EnvironmentGpuTest : public GpuTest {
protected:
    // environment_radiance() on the device for `dirs`; `specialized` bakes the kind in.
    std::vector<glm::vec3> evaluate(const Environment& env, const std::vector<glm::vec3>& dirs,
                                    bool specialized) {
        vk::Context& c = ctx();
        const image::GpuEnvironment genv(c, env);
        const auto n = static_cast<uint32_t>(dirs.size());
        vk::Buffer in(c, dirs.size() * sizeof(glm::vec3), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                      vk::MemoryUse::Device, "directions");
        vk::Buffer out(c, dirs.size() * sizeof(glm::vec3), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                       vk::MemoryUse::Device, "radiance");
        in.upload(std::span<const glm::vec3>(dirs));
        std::vector<uint32_t> spec;
        if (specialized) spec.push_back(genv.params().kind);
        vk::ComputePipeline pipeline(
            c, {"environment eval",
                spirv_test::find(specialized ? "test_environment_eval_specialized" : "test_environment_eval"),
                {{gpu::kEnvironmentEvalBindingDirections, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {gpu::kEnvironmentEvalBindingRadiance, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {gpu::kBindingEnvironmentMap, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}},
                spec,
                sizeof(gpu::EnvironmentEvalPush)});
        vk::DescriptorSet set(c, pipeline);
        set.bind(gpu::kEnvironmentEvalBindingDirections, in)
            .bind(gpu::kEnvironmentEvalBindingRadiance, out)
            .bind(gpu::kBindingEnvironmentMap, genv.map());
        vk::CommandBatch batch(c, "environment eval");
        batch.dispatch(set, gpu::EnvironmentEvalPush{genv.params(), n},
                       vk::group_count(n, gpu::kEnvironmentEvalGroupSize));
        batch.submit_and_wait();
        return out.download_all<glm::vec3>();
    }

    // Largest |gpu - reference| over all directions and channels.
    double max_error(const Environment& env, const std::vector<glm::vec3>& dirs, bool specialized) {
        const auto got = evaluate(env, dirs, specialized);
        double worst = 0.0;
        for (std::size_t i = 0; i < dirs.size(); ++i) {
            const glm::dvec3 ref = image::environment_radiance(env, glm::dvec3(dirs[i]));
            for (int c = 0; c < 3; ++c) {
                const double e = std::fabs(double(got[i][c]) - ref[c]);
                if (!(e <= worst)) worst = e; // NaN propagates as a failure
            }
        }
        return worst;
    }
};

// Axes, the seam (+z) from both sides, near the poles, and random directions of random length.
std::vector<glm::vec3> test_directions() {
    std::vector<glm::vec3> d = {{1, 0, 0},        {-1, 0, 0},       {0, 1, 0},        {0, -1, 0},
                                {0, 0, 1},        {0, 0, -1},       {1e-6f, 0.3f, 1}, {-1e-6f, 0.3f, 1},
                                {1e-4f, 1, 1e-4f}, {-1e-4f, -1, 2e-4f}, {0.5f, 0.5f, 0.5f}};
    std::mt19937 rng(12);
    std::normal_distribution<float> n;
    std::uniform_real_distribution<float> len(0.5f, 2.0f);
    while (d.size() < 4096) {
        const glm::vec3 v(n(rng), n(rng), n(rng));
        if (glm::length(v) > 1e-3f) d.push_back(glm::normalize(v) * len(rng));
    }
    return d;
}

Environment random_map(int w, int h, float intensity, float rotation) {
    image::Image img(w, h);
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (const char* c : {"R", "G", "B"})
        for (float& v : img.add(c, image::SampleType::Float).values) v = u(rng);
    return image::map_environment(img, "random", intensity, rotation);
}

TEST_F(EnvironmentGpuTest, ConstantAndSkyMatchTheReference) {
    const auto dirs = test_directions();
    // A handful of float operations on values <= 2: 1e-5 is ~100 ulp of headroom.
    const Environment constant = image::constant_environment({0.3f, 0.6f, 0.9f}, 2.0f);
    EXPECT_LE(max_error(constant, dirs, false), 1e-5);
    EXPECT_LE(max_error(constant, dirs, true), 1e-5);
    image::SkyColors colors;
    colors.ground = {0.05f, 0.1f, 0.0f};
    const Environment sky = image::sky_environment(colors, 1.5f);
    EXPECT_LE(max_error(sky, dirs, false), 1e-5);
    EXPECT_LE(max_error(sky, dirs, true), 1e-5);
}

TEST_F(EnvironmentGpuTest, MapMatchesTheReference) {
    // Tolerance: environment.glsl's own atan is a few ulps (< 2e-6 rad) on any device, so u and
    // v move by < 64 / (2 pi) * 2e-6 = 2e-5 texels, plus the rounding of u * 64 in float
    // (< 4e-6 texels); neighbouring texels differ by at most 1 and intensity is 1.5, so the
    // lookup is within 1.5 * (2 * 2.4e-5) = 7e-5, plus the bilinear arithmetic's few ulps of
    // values <= 1.5: 1e-4. A wrong convention (a flipped u, a half-texel offset, no wrap) is
    // off by ~0.3 on average and far more at worst.
    const auto dirs = test_directions();
    const Environment env = random_map(64, 32, 1.5f, 37.0f);
    const double tolerance = 1e-4;
    const double plain = max_error(env, dirs, false);
    const double specialized = max_error(env, dirs, true);
    EXPECT_LE(plain, tolerance);
    EXPECT_LE(specialized, tolerance);
    RecordProperty("max_error", std::to_string(plain));
    // A map one texel wide: wrapping onto itself.
    EXPECT_LE(max_error(random_map(1, 8, 1.0f, 0.0f), dirs, false), tolerance);
}

TEST_F(EnvironmentGpuTest, ParamsCarryTheEnvironment) {
    const Environment env = random_map(4, 2, 2.5f, 90.0f);
    const gpu::EnvironmentParams p = image::environment_params(env);
    EXPECT_EQ(p.kind, gpu::kEnvironmentMap);
    EXPECT_EQ(p.map_width, 4u);
    EXPECT_EQ(p.map_height, 2u);
    EXPECT_EQ(p.intensity, 2.5f);
    EXPECT_NEAR(p.cos_rotation, 0.0f, 1e-7f);
    EXPECT_EQ(p.sin_rotation, 1.0f);
    const gpu::EnvironmentParams s = image::environment_params(image::sky_environment());
    EXPECT_EQ(s.kind, gpu::kEnvironmentSky);
    EXPECT_EQ(s.map_width, 1u); // the dummy texel
    EXPECT_EQ(s.cos_rotation, 1.0f);
}

} // namespace
} // namespace fg::test
