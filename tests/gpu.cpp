#include "gpu.h"

#include <memory>

namespace fg::test {
namespace {
std::unique_ptr<vk::Context>& holder() {
    static std::unique_ptr<vk::Context> ctx;
    return ctx;
}
} // namespace

vk::Context& gpu() {
    auto& ctx = holder();
    if (!ctx) {
        vk::ContextOptions options;
        options.validation = true;
        ctx = std::make_unique<vk::Context>(options);
    }
    return *ctx;
}

void destroy_gpu() { holder().reset(); }

void GpuTest::SetUp() { messages_before_ = gpu().validation_message_count(); }

void GpuTest::TearDown() {
    const auto messages = gpu().validation_messages();
    for (std::size_t i = messages_before_; i < messages.size(); ++i)
        ADD_FAILURE() << "Vulkan validation: " << messages[i];
}

} // namespace fg::test
