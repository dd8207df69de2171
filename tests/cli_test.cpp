// The furgather executable as a user meets it: help, version, devices, and the exit codes of
// bad usage.
#include "cli_run.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace fg::test {

RunResult run_furgather(const std::string& args, const std::string& prefix) {
    const std::string cmd = prefix + " " + std::string(FURGATHER_EXE) + " " + args + " 2>&1";
    RunResult r{-1, {}};
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) r.output += buf.data();
    const int status = pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

namespace {

TEST(Cli, HelpAndVersion) {
    auto help = run_furgather("--help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.output.find("usage: furgather"), std::string::npos);
    auto version = run_furgather("--version");
    EXPECT_EQ(version.exit_code, 0);
    EXPECT_EQ(version.output, std::string("furgather ") + FURGATHER_VERSION + "\n");
}

TEST(Cli, DevicesListsLavapipeWithItsLimits) {
    auto r = run_furgather("devices");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("* 0: llvmpipe"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("maxStorageBufferRange"), std::string::npos);
}

TEST(Cli, BadUsageExitsWithTwo) {
    EXPECT_EQ(run_furgather("").exit_code, 2);
    EXPECT_EQ(run_furgather("frobnicate").exit_code, 2);
    auto r = run_furgather("--device 7 devices");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("no Vulkan device matches '7'"), std::string::npos) << r.output;
    EXPECT_EQ(run_furgather("--device").exit_code, 2);
}

TEST(Cli, NoVulkanDriverGivesTheInstallHintAndExitTwo) {
    auto r = run_furgather("devices",
                           "env VK_DRIVER_FILES=/nonexistent.json VK_ICD_FILENAMES=/nonexistent.json");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("mesa-vulkan-drivers"), std::string::npos) << r.output;
}

} // namespace
} // namespace fg::test
