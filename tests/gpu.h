#pragma once
// The Vulkan context the tests share: lavapipe (ctest pins VK_DRIVER_FILES), validation on.
// GpuTest fails any test during which a validation message was printed.
#include "vk/context.h"

#include <gtest/gtest.h>

namespace fg::test {

// Created on first use, destroyed at exit. Throws if validation is not installed.
vk::Context& gpu();

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    vk::Context& ctx() { return gpu(); }

private:
    uint64_t messages_before_ = 0;
};

} // namespace fg::test
