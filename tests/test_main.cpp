// furgather_tests' main: GoogleTest, plus a last check that no validation message slipped out
// of a test that does not use GpuTest (destroying the shared context can also report leaks).
#include "gpu.h"

#include <gtest/gtest.h>

namespace fg::test {
void destroy_gpu();
}

namespace {

class ValidationEnvironment : public ::testing::Environment {
public:
    void TearDown() override {
        const uint64_t before = fg::vk::process_validation_message_count();
        fg::test::destroy_gpu();
        const uint64_t after = fg::vk::process_validation_message_count();
        if (after != before)
            ADD_FAILURE() << (after - before)
                          << " validation message(s) while destroying the context (see stderr)";
    }
};

} // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::AddGlobalTestEnvironment(new ValidationEnvironment);
    return RUN_ALL_TESTS();
}
