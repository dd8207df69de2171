// The Vulkan runtime end to end: a storage buffer, a texel buffer, push and specialization
// constants reach runtime.comp as the host laid them out, and timestamps come back.
#include "core/error.h"
#include "gpu.h"
#include "runtime_test_layout.h"
#include "vk/buffer.h"
#include "vk/command_batch.h"
#include "vk/pipeline.h"
#include "vk/spirv_registry.h"

#include <bit>
#include <vector>

namespace fg::test {
namespace {

using gpu::RuntimeTestOut;
using gpu::RuntimeTestPush;

class RuntimeTest : public GpuTest {};

TEST_F(RuntimeTest, BuffersPushAndSpecializationConstantsReachTheShader) {
    vk::Context& c = ctx();
    const uint32_t n = 1000; // not a multiple of the group size: the tail must be guarded
    std::vector<float> in(n);
    std::vector<glm::vec4> texels(n);
    for (uint32_t i = 0; i < n; ++i) {
        in[i] = static_cast<float>(i) * 0.5f;
        texels[i] = {float(i), -float(i), 1.0f / float(i + 1), 7.0f};
    }
    vk::Buffer input(c, n * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device, "in");
    vk::Buffer texel_buf(c, n * sizeof(glm::vec4), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                         vk::MemoryUse::Device, "texels");
    vk::Buffer output(c, (n + 1) * sizeof(RuntimeTestOut), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                      vk::MemoryUse::Device, "out");
    input.upload(std::span<const float>(in));
    texel_buf.upload(std::span<const glm::vec4>(texels));
    vk::TexelView view(c, texel_buf, VK_FORMAT_R32G32B32A32_SFLOAT, "texels view");

    const float offset = 3.25f;
    vk::ComputePipeline pipeline(
        c, {"runtime test", spirv_test::find("test_runtime"),
            {{gpu::kRuntimeTestBindingInput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
             {gpu::kRuntimeTestBindingTexels, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
             {gpu::kRuntimeTestBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
            {std::bit_cast<uint32_t>(offset)},
            sizeof(RuntimeTestPush)});
    vk::DescriptorSet set(c, pipeline);
    set.bind(gpu::kRuntimeTestBindingInput, input)
        .bind(gpu::kRuntimeTestBindingTexels, view)
        .bind(gpu::kRuntimeTestBindingOutput, output);

    vk::CommandBatch batch(c, "runtime test");
    batch.fill(output, 0xffffffffu);
    batch.dispatch(set, RuntimeTestPush{2.0f, n}, vk::group_count(n, gpu::kRuntimeTestGroupSize), 1,
                   1, "runtime");
    batch.submit_and_wait();

    const auto out = output.download_all<RuntimeTestOut>();
    for (uint32_t i = 0; i < n; ++i) {
        ASSERT_EQ(out[i].scaled, in[i] * 2.0f + offset) << i;
        ASSERT_EQ(out[i].texel, texels[i]) << i;
        ASSERT_EQ(out[i].invocation, i);
    }
    // The guard: the element past `count` keeps the fill pattern.
    EXPECT_EQ(std::bit_cast<uint32_t>(out[n].scaled), 0xffffffffu);

    ASSERT_EQ(batch.timings().size(), 1u);
    if (c.timestamps_supported()) {
        EXPECT_GT(batch.timings()[0].milliseconds, 0.0);
    }
}

TEST_F(RuntimeTest, UnboundDescriptorsAndWrongPushSizesAreRefused) {
    vk::Context& c = ctx();
    vk::ComputePipeline pipeline(
        c, {"runtime test", spirv_test::find("test_runtime"),
            {{gpu::kRuntimeTestBindingInput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
             {gpu::kRuntimeTestBindingTexels, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
             {gpu::kRuntimeTestBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
            {},
            sizeof(RuntimeTestPush)});
    vk::DescriptorSet set(c, pipeline);
    vk::CommandBatch batch(c, "refusals");
    EXPECT_THROW(batch.dispatch(set, RuntimeTestPush{1.0f, 1}, 1), DeviceError);
    vk::Buffer b(c, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device, "b");
    EXPECT_THROW(set.bind(gpu::kRuntimeTestBindingTexels, b), DeviceError);
    EXPECT_THROW(set.bind(17, b), DeviceError);
    EXPECT_THROW(spirv_test::find("no such program"), DeviceError);
}

TEST_F(RuntimeTest, UploadAndDownloadAtOffsetsAndBoundsAreChecked) {
    vk::Context& c = ctx();
    vk::Buffer b(c, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device, "b");
    const uint32_t words[4] = {1, 2, 3, 4};
    b.upload(words, sizeof(words), 128);
    uint32_t back[4] = {};
    b.download(back, sizeof(back), 128);
    EXPECT_EQ(back[3], 4u);
    EXPECT_THROW(b.upload(words, sizeof(words), 250), DeviceError);
    EXPECT_THROW(vk::Buffer(c, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device, "zero"),
                 DeviceError);
    EXPECT_GE(c.peak_allocated_bytes(), 256u);
}

} // namespace
} // namespace fg::test
