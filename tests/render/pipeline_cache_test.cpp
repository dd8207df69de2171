// The pipeline cache on disk (render/pipeline_cache.h): what one run writes, the next reads; a
// file that is cut short, corrupt, not ours or made for another device or driver is ignored with
// a warning (never handed to the driver) and replaced; a place that cannot be written is a
// warning, never a failure of the render. (Lavapipe keeps no code in its cache, only the
// header: these tests check the file's handling, not a speed-up.)
#include "gpu.h"
#include "occlusion_test_layout.h"
#include "render/pipeline_cache.h"
#include "render/pipeline_library.h"
#include "vk/spirv_registry.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace fg::test {
namespace {

class PipelineCacheFile : public GpuTest {
protected:
    void SetUp() override {
        GpuTest::SetUp();
        dir_ = std::filesystem::temp_directory_path() /
               ("furgather-pipeline-cache-test-" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir_);
        file_ = dir_ / "sub" / "pipelines.bin"; // the directory is created on save
    }
    void TearDown() override {
        std::filesystem::remove_all(dir_);
        GpuTest::TearDown();
    }
    // One pipeline built through a library whose cache lives in `file`; the library's end saves.
    std::string build_one(const std::filesystem::path& file, bool* loaded = nullptr) {
        render::PipelineLibrary lib(ctx(), file);
        if (loaded) *loaded = lib.cache().loaded();
        const char* program = "test_layer_eval";
        lib.get(program, {program,
                          spirv_test::find(program),
                          {{gpu::kLayerEvalBindingInput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                           {gpu::kLayerEvalBindingOutput, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                           {gpu::kLayerEvalBindingTable, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}},
                          {},
                          sizeof(gpu::LayerEvalPush)});
        return lib.cache().warning();
    }
    std::vector<uint8_t> read(const std::filesystem::path& f) {
        std::ifstream in(f, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }
    void write(const std::filesystem::path& f, const std::vector<uint8_t>& bytes) {
        std::ofstream out(f, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
    std::filesystem::path dir_, file_;
};

TEST_F(PipelineCacheFile, WhatOneRunWritesTheNextReads) {
    bool loaded = true;
    EXPECT_EQ(build_one(file_, &loaded), "");
    EXPECT_FALSE(loaded); // no file yet
    const std::vector<uint8_t> bytes = read(file_);
    ASSERT_GE(bytes.size(), 32u + sizeof(VkPipelineCacheHeaderVersionOne));
    EXPECT_EQ(render::pipeline_cache_problem(ctx(), bytes), "");
    EXPECT_EQ(build_one(file_, &loaded), "");
    EXPECT_TRUE(loaded);
    // No stray temporaries next to it.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(file_.parent_path()),
                            std::filesystem::directory_iterator()), 1);
}

TEST_F(PipelineCacheFile, CorruptFilesAreIgnoredWithAWarningAndReplaced) {
    build_one(file_);
    const std::vector<uint8_t> good = read(file_);
    ASSERT_GT(good.size(), 40u);
    std::vector<uint8_t> flipped = good;
    flipped[40] ^= 0x10u; // inside the driver's header
    const std::vector<uint8_t> cut(good.begin(), good.end() - 1);
    const std::vector<uint8_t> garbage(1000, 0xabu);
    const struct {
        const char* what;
        std::vector<uint8_t> bytes;
        const char* says;
    } cases[] = {{"a flipped bit", flipped, "checksum"},
                 {"a file cut short", cut, "bytes of data"},
                 {"a header cut short", {good.begin(), good.begin() + 20}, "shorter than its header"},
                 {"not ours", garbage, "not a furgather pipeline cache"},
                 {"empty", {}, "shorter than its header"}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.what);
        write(file_, c.bytes);
        bool loaded = true;
        const std::string warning = build_one(file_, &loaded);
        EXPECT_FALSE(loaded);
        EXPECT_NE(warning.find(c.says), std::string::npos) << warning;
        EXPECT_NE(warning.find(file_.string()), std::string::npos) << warning;
        EXPECT_EQ(render::pipeline_cache_problem(ctx(), read(file_)), ""); // replaced by a good one
    }
}

TEST_F(PipelineCacheFile, ACacheFromAnotherDeviceOrDriverIsIgnored) {
    build_one(file_);
    const std::vector<uint8_t> good = read(file_);
    std::vector<uint8_t> data(good.begin() + 32, good.end()); // the driver's part
    VkPipelineCacheHeaderVersionOne h{};
    ASSERT_GE(data.size(), sizeof h);
    std::memcpy(&h, data.data(), sizeof h);
    for (int which = 0; which < 3; ++which) {
        VkPipelineCacheHeaderVersionOne other = h;
        if (which == 0) other.vendorID ^= 0x1u;
        if (which == 1) other.deviceID ^= 0x100u;
        if (which == 2) other.pipelineCacheUUID[3] ^= 0x5au;
        std::vector<uint8_t> d = data;
        std::memcpy(d.data(), &other, sizeof other);
        write(file_, render::pipeline_cache_file_bytes(d)); // a well-formed file of ours
        bool loaded = true;
        const std::string warning = build_one(file_, &loaded);
        EXPECT_FALSE(loaded);
        EXPECT_NE(warning.find(which < 2 ? "another device" : "another driver"), std::string::npos) << warning;
    }
}

TEST_F(PipelineCacheFile, APlaceThatCannotBeWrittenIsOnlyAWarning) {
    std::filesystem::create_directories(dir_);
    write(dir_ / "a-file", {1, 2, 3});
    EXPECT_EQ(build_one(dir_ / "a-file" / "pipelines.bin"), ""); // save warns on stderr, no throw
    EXPECT_EQ(read(dir_ / "a-file"), (std::vector<uint8_t>{1, 2, 3}));
}

TEST_F(PipelineCacheFile, TheEnvironmentPlacesOrTurnsItOff) {
    const char* old = std::getenv("FURGATHER_PIPELINE_CACHE");
    const std::string saved = old ? old : "";
    ::setenv("FURGATHER_PIPELINE_CACHE", "off", 1);
    EXPECT_TRUE(render::default_pipeline_cache_file(ctx()).empty());
    ::setenv("FURGATHER_PIPELINE_CACHE", dir_.c_str(), 1);
    const std::filesystem::path f = render::default_pipeline_cache_file(ctx());
    EXPECT_EQ(f.parent_path(), dir_);
    EXPECT_EQ(f.filename().string().rfind("pipelines-", 0), 0u);
    ::unsetenv("FURGATHER_PIPELINE_CACHE");
    ::setenv("XDG_CACHE_HOME", dir_.c_str(), 1);
    EXPECT_EQ(render::default_pipeline_cache_file(ctx()).parent_path(), dir_ / "furgather");
    ::unsetenv("XDG_CACHE_HOME");
    if (old) ::setenv("FURGATHER_PIPELINE_CACHE", saved.c_str(), 1);
}

} // namespace
} // namespace fg::test
