#pragma once
// The environment on the device: EnvironmentParams for a pass's push or uniform block, and the
// map as an RGBA32F uniform texel buffer for kBindingEnvironmentMap. Without a map the buffer
// is one black texel, since every binding of a pipeline must be written.
#include "environment_layout.h"
#include "image/environment.h"
#include "vk/buffer.h"

namespace fg::vk {
class Context;
}

namespace fg::image {

// Pure: what environment.glsl needs to reproduce environment_radiance(env, dir).
gpu::EnvironmentParams environment_params(const Environment& env);

class GpuEnvironment {
public:
    // Uploads the map (16 bytes per texel: a 4096x2048 map takes 128 MiB). Throws
    // fg::DeviceError when it exceeds the device's texel buffer limit.
    GpuEnvironment(vk::Context& ctx, const Environment& env);

    const gpu::EnvironmentParams& params() const { return params_; }
    const vk::TexelView& map() const { return view_; }

private:
    gpu::EnvironmentParams params_{};
    vk::Buffer buffer_;
    vk::TexelView view_;
};

} // namespace fg::image
