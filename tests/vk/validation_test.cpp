// The validation check itself must be able to fail: a deliberate API misuse on a private
// context has to be caught and counted, or "no validation message" would prove nothing.
#include "vk/context.h"

#include <gtest/gtest.h>

namespace fg::test {
namespace {

TEST(Validation, APlantedMisuseIsReported) {
    vk::ContextOptions options;
    options.validation = true;
    vk::Context c(options);
    ASSERT_EQ(c.validation_message_count(), 0u);
    // VUID-VkBufferCreateInfo-size-00912: size must be greater than 0.
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = 0;
    bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    (void)vkCreateBuffer(c.device(), &bci, nullptr, &buffer); // the misuse is the point
    if (buffer) vkDestroyBuffer(c.device(), buffer, nullptr);
    EXPECT_GE(c.validation_message_count(), 1u);
    bool named = false;
    for (const auto& m : c.validation_messages())
        named = named || m.find("00912") != std::string::npos;
    EXPECT_TRUE(named) << "the message should carry the VUID";
}

TEST(Validation, TheTestsRunOnLavapipe) {
    // ctest pins VK_DRIVER_FILES to lavapipe's manifest; a GPU machine must still test the CPU
    // device. A separate, named run (README) covers a GPU.
    vk::ContextOptions options;
    options.validation = true;
    vk::Context c(options);
    EXPECT_EQ(c.info().type, VK_PHYSICAL_DEVICE_TYPE_CPU) << c.info().name;
    EXPECT_NE(c.info().name.find("llvmpipe"), std::string::npos) << c.info().name;
}

} // namespace
} // namespace fg::test
