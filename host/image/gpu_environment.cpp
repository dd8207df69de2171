#include "image/gpu_environment.h"

#include "bindings.h"
#include "vk/context.h"

#include <cmath>
#include <numbers>

namespace fg::image {

gpu::EnvironmentParams environment_params(const Environment& env) {
    gpu::EnvironmentParams p{};
    switch (env.kind) {
    case EnvironmentKind::Constant: p.kind = gpu::kEnvironmentConstant; break;
    case EnvironmentKind::Sky: p.kind = gpu::kEnvironmentSky; break;
    case EnvironmentKind::Map: p.kind = gpu::kEnvironmentMap; break;
    }
    p.constant_radiance = env.constant;
    p.sky_zenith = env.sky.zenith;
    p.sky_horizon = env.sky.horizon;
    p.sky_ground = env.sky.ground;
    // In double, so the float the shader sees is the correctly rounded cos and sin.
    const double a = double(env.rotation_degrees) * std::numbers::pi / 180.0;
    p.cos_rotation = static_cast<float>(std::cos(a));
    p.sin_rotation = static_cast<float>(std::sin(a));
    p.intensity = env.intensity;
    const bool map = env.kind == EnvironmentKind::Map && !env.texels.empty();
    p.map_width = map ? static_cast<uint32_t>(env.width) : 1u;
    p.map_height = map ? static_cast<uint32_t>(env.height) : 1u;
    return p;
}

GpuEnvironment::GpuEnvironment(vk::Context& ctx, const Environment& env)
    : params_(environment_params(env)) {
    const bool map = env.kind == EnvironmentKind::Map && !env.texels.empty();
    const glm::vec4 dummy{0.0f};
    const std::size_t texels = map ? env.texels.size() : 1;
    buffer_ = vk::Buffer(ctx, texels * sizeof(glm::vec4), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                         vk::MemoryUse::Device, "environment map " + env.source);
    buffer_.upload(map ? env.texels.data() : &dummy, texels * sizeof(glm::vec4));
    view_ = vk::TexelView(ctx, buffer_, gpu::texel_format(gpu::kBindingEnvironmentMap),
                          "environment map view");
}

} // namespace fg::image
