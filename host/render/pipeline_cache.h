#pragma once
// Compiled pipelines kept on disk between runs (a VkPipelineCache), so that a render after the
// first skips the shader compiles the driver can reuse. One file per device model:
// <dir>/pipelines-<vendor>-<device>.bin, where <dir> is $FURGATHER_PIPELINE_CACHE, else
// $XDG_CACHE_HOME/furgather, else ~/.cache/furgather; FURGATHER_PIPELINE_CACHE=off turns it off
// (the test suite runs with it off). The file is a small header of our own (magic, version, the
// data's size and checksum) and the driver's data, whose own header must name this device
// (vendor, device id, pipelineCacheUUID): anything else (truncated, corrupt, from another device
// or driver) is ignored with a warning and replaced, never handed to the driver. Written
// atomically (image/atomic_file.h); when several processes write, the last one's cache stays.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fg::vk {
class Context;
}

namespace fg::render {

// The cache file for this context's device from the environment (empty: caching off).
std::filesystem::path default_pipeline_cache_file(const vk::Context& ctx);

// Why `data` (a whole cache file) cannot serve `ctx`'s device; empty when it can.
std::string pipeline_cache_problem(const vk::Context& ctx, const std::vector<uint8_t>& data);
// The file's bytes for the driver's `data`.
std::vector<uint8_t> pipeline_cache_file_bytes(const std::vector<uint8_t>& data);

class PipelineCache {
public:
    // `file` empty: an in-memory cache only, nothing read or written. Warnings (an unusable
    // file) go to stderr.
    PipelineCache(vk::Context& ctx, std::filesystem::path file);
    ~PipelineCache(); // save()s, warning on failure
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;

    VkPipelineCache handle() const { return cache_; }
    bool loaded() const { return loaded_bytes_ > 0; } // a usable file was read
    const std::string& warning() const { return warning_; } // why a file present was not used
    // Writes the file when the driver's data differs from what was read. Never throws: a
    // failure is a warning (the cache only saves time).
    void save() noexcept;

private:
    vk::Context& ctx_;
    std::filesystem::path file_;
    VkPipelineCache cache_ = VK_NULL_HANDLE;
    std::vector<uint8_t> read_; // the driver's data as read (empty: none)
    std::size_t loaded_bytes_ = 0;
    std::string warning_;
};

} // namespace fg::render
