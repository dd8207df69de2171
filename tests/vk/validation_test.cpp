// The validation check itself must be able to fail: a deliberate API misuse on a private
// context has to be caught and counted, or "no validation message" would prove nothing.
#include "core/error.h"
#include "vk/context.h"
#include "vk/one_shot.h"

#include <gtest/gtest.h>

#include <string>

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
    // Nothing is submitted after a message (a driver may crash on invalid work); the next
    // submission, with no new message, goes through.
    {
        vk::OneShot first(c, "after the misuse");
        try {
            first.submit_and_wait();
            ADD_FAILURE() << "submitted after a validation message";
        } catch (const DeviceError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("'after the misuse' not submitted"), std::string::npos) << what;
            EXPECT_NE(what.find("00912"), std::string::npos) << what;
        }
    }
    vk::OneShot second(c, "clean");
    EXPECT_NO_THROW(second.submit_and_wait());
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
