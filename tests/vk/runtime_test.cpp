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
#include <memory>
#include <vector>

namespace fg::test {
namespace {

using gpu::RuntimeTestOut;
using gpu::RuntimeTestPush;

class RuntimeTest : public GpuTest {};

// runtime.comp bound to n inputs, n texels and n + 1 outputs (the last one a guard).
struct RuntimeSetup {
    static constexpr float kOffset = 3.25f; // the specialization constant
    std::vector<float> in;
    std::vector<glm::vec4> texels;
    vk::Buffer input, texel_buf, output;
    std::unique_ptr<vk::TexelView> view;
    std::unique_ptr<vk::ComputePipeline> pipeline;
    std::unique_ptr<vk::DescriptorSet> set;

    RuntimeSetup(vk::Context& c, uint32_t n) : in(n), texels(n) {
        for (uint32_t i = 0; i < n; ++i) {
            in[i] = static_cast<float>(i) * 0.5f;
            texels[i] = {float(i), -float(i), 1.0f / float(i + 1), 7.0f};
        }
        input = vk::Buffer(c, n * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device, "in");
        texel_buf = vk::Buffer(c, n * sizeof(glm::vec4), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                               vk::MemoryUse::Device, "texels");
        output = vk::Buffer(c, (n + 1) * sizeof(RuntimeTestOut), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            vk::MemoryUse::Device, "out");
        input.upload(std::span<const float>(in));
        texel_buf.upload(std::span<const glm::vec4>(texels));
        view = std::make_unique<vk::TexelView>(c, texel_buf, VK_FORMAT_R32G32B32A32_SFLOAT, "texels view");
        pipeline = std::make_unique<vk::ComputePipeline>(
            c, vk::PipelineDesc{"runtime test", spirv_test::find("test_runtime"),
                                {{gpu::kRuntimeTestBindingInput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                                 {gpu::kRuntimeTestBindingTexels, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
                                 {gpu::kRuntimeTestBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                                {std::bit_cast<uint32_t>(kOffset)},
                                sizeof(RuntimeTestPush)});
        set = std::make_unique<vk::DescriptorSet>(c, *pipeline);
        set->bind(gpu::kRuntimeTestBindingInput, input)
            .bind(gpu::kRuntimeTestBindingTexels, *view)
            .bind(gpu::kRuntimeTestBindingOutput, output);
    }
};

TEST_F(RuntimeTest, BuffersPushAndSpecializationConstantsReachTheShader) {
    vk::Context& c = ctx();
    const uint32_t n = 1000; // not a multiple of the group size: the tail must be guarded
    RuntimeSetup r(c, n);
    const std::vector<float>& in = r.in;
    const std::vector<glm::vec4>& texels = r.texels;
    const float offset = RuntimeSetup::kOffset;
    vk::Buffer& output = r.output;
    vk::DescriptorSet& set = *r.set;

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

TEST_F(RuntimeTest, PassesWithTheSameLabelInARowAreTimedAsOneSpan) {
    // 100 dispatches of one label (more than the 64 passes the pool could time one by one),
    // then another label, then the first again: three spans, all measured.
    vk::Context& c = ctx();
    const uint32_t n = 256;
    RuntimeSetup r(c, n);
    vk::CommandBatch batch(c, "spans");
    const uint32_t groups = vk::group_count(n, gpu::kRuntimeTestGroupSize);
    for (int i = 0; i < 100; ++i) batch.dispatch(*r.set, RuntimeTestPush{2.0f, n}, groups, 1, 1, "many");
    batch.dispatch(*r.set, RuntimeTestPush{2.0f, n}, groups, 1, 1, "one");
    batch.dispatch(*r.set, RuntimeTestPush{2.0f, n}, groups, 1, 1, "many");
    batch.submit_and_wait();
    ASSERT_EQ(batch.timings().size(), 3u);
    EXPECT_EQ(batch.timings()[0].label, "many");
    EXPECT_EQ(batch.timings()[1].label, "one");
    EXPECT_EQ(batch.timings()[2].label, "many");
    if (c.timestamps_supported()) {
        for (const vk::PassTiming& t : batch.timings()) EXPECT_GT(t.milliseconds, 0.0) << t.label;
        // The span holds all 100 dispatches: longer than the single ones around it.
        EXPECT_GT(batch.timings()[0].milliseconds, batch.timings()[1].milliseconds);
    }
    // A pool for one span: the spans after it are listed, untimed; a fill ends a span.
    vk::CommandBatch small(c, "one span", 1);
    for (const char* label : {"a", "b", "b", "c"})
        small.dispatch(*r.set, RuntimeTestPush{2.0f, n}, groups, 1, 1, label);
    small.fill(r.output, 0u);
    small.dispatch(*r.set, RuntimeTestPush{2.0f, n}, groups, 1, 1, "c");
    small.submit_and_wait();
    ASSERT_EQ(small.timings().size(), 4u);
    EXPECT_EQ(small.timings()[1].label, "b");
    EXPECT_EQ(small.timings()[3].label, "c");
    if (c.timestamps_supported()) {
        EXPECT_GT(small.timings()[0].milliseconds, 0.0);
    }
    for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(small.timings()[i].milliseconds, 0.0) << i;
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
