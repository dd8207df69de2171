#include "render/pipeline_cache.h"

#include "core/error.h"
#include "image/atomic_file.h"
#include "vk/check.h"
#include "vk/context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

namespace fg::render {
namespace {

constexpr char kMagic[8] = {'F', 'G', 'P', 'C', 'A', 'C', 'H', 'E'};
constexpr uint32_t kVersion = 1;

// Our header before the driver's data: a file cut short or changed on disk is caught here,
// before the driver sees a byte of it (drivers differ in how well they check).
struct FileHeader {
    char magic[8];
    uint32_t version;
    uint32_t header_bytes;
    uint64_t data_bytes;
    uint64_t checksum; // FNV-1a 64 of the data
};
static_assert(sizeof(FileHeader) == 32);

uint64_t fnv1a(const uint8_t* p, std::size_t n) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

std::string hex(uint32_t v) {
    char b[16];
    std::snprintf(b, sizeof b, "%04x", v);
    return b;
}

void warn(const std::string& message) { std::fprintf(stderr, "warning: %s\n", message.c_str()); }

} // namespace

std::filesystem::path default_pipeline_cache_file(const vk::Context& ctx) {
    std::filesystem::path dir;
    const char* env = std::getenv("FURGATHER_PIPELINE_CACHE");
    if (env && *env) {
        if (std::strcmp(env, "off") == 0) return {};
        dir = env;
    } else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
        dir = std::filesystem::path(xdg) / "furgather";
    } else if (const char* home = std::getenv("HOME"); home && *home) {
        dir = std::filesystem::path(home) / ".cache" / "furgather";
    } else {
        return {};
    }
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(ctx.physical_device(), &p);
    return dir / ("pipelines-" + hex(p.vendorID) + "-" + hex(p.deviceID) + ".bin");
}

std::string pipeline_cache_problem(const vk::Context& ctx, const std::vector<uint8_t>& file) {
    FileHeader h{};
    if (file.size() < sizeof h) return "shorter than its header";
    std::memcpy(&h, file.data(), sizeof h);
    if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return "not a furgather pipeline cache";
    if (h.version != kVersion || h.header_bytes != sizeof h)
        return "version " + std::to_string(h.version) + " (this build reads " + std::to_string(kVersion) + ")";
    if (h.data_bytes != file.size() - sizeof h)
        return "holds " + std::to_string(file.size() - sizeof h) + " bytes of data, its header says " +
               std::to_string(h.data_bytes);
    const uint8_t* data = file.data() + sizeof h;
    if (fnv1a(data, std::size_t(h.data_bytes)) != h.checksum) return "checksum mismatch (corrupt)";
    VkPipelineCacheHeaderVersionOne v{};
    if (h.data_bytes < sizeof v) return "the driver's header is cut short";
    std::memcpy(&v, data, sizeof v);
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(ctx.physical_device(), &p);
    if (v.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE || v.headerSize < sizeof v ||
        v.headerSize > h.data_bytes)
        return "the driver's header is not version one";
    if (v.vendorID != p.vendorID || v.deviceID != p.deviceID)
        return "made for another device (vendor " + hex(v.vendorID) + ", device " + hex(v.deviceID) + ")";
    if (std::memcmp(v.pipelineCacheUUID, p.pipelineCacheUUID, VK_UUID_SIZE) != 0)
        return "made by another driver version (pipelineCacheUUID differs)";
    return {};
}

std::vector<uint8_t> pipeline_cache_file_bytes(const std::vector<uint8_t>& data) {
    FileHeader h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.version = kVersion;
    h.header_bytes = sizeof h;
    h.data_bytes = data.size();
    h.checksum = fnv1a(data.data(), data.size());
    std::vector<uint8_t> out(sizeof h + data.size());
    std::memcpy(out.data(), &h, sizeof h);
    if (!data.empty()) std::memcpy(out.data() + sizeof h, data.data(), data.size());
    return out;
}

PipelineCache::PipelineCache(vk::Context& ctx, std::filesystem::path file) : ctx_(ctx), file_(std::move(file)) {
    std::vector<uint8_t> bytes;
    if (!file_.empty()) {
        std::error_code ec;
        if (std::filesystem::exists(file_, ec)) {
            std::ifstream in(file_, std::ios::binary);
            bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
            const bool read = in.is_open() && !in.bad();
            const std::string problem = read ? pipeline_cache_problem(ctx, bytes) : "cannot be read";
            if (!problem.empty()) {
                warning_ = "pipeline cache " + file_.string() + ": " + problem + "; ignored (rebuilt)";
                warn(warning_);
                bytes.clear();
            }
        }
    }
    VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    if (!bytes.empty()) {
        ci.initialDataSize = bytes.size() - sizeof(FileHeader);
        ci.pInitialData = bytes.data() + sizeof(FileHeader);
        read_.assign(bytes.begin() + sizeof(FileHeader), bytes.end());
    }
    if (!read_.empty() && vkCreatePipelineCache(ctx.device(), &ci, nullptr, &cache_) != VK_SUCCESS) {
        // The driver refused data that passed our checks: start empty rather than fail a render.
        cache_ = VK_NULL_HANDLE;
        warning_ = "pipeline cache " + file_.string() + ": the driver refused it; ignored (rebuilt)";
        warn(warning_);
        read_.clear();
        ci.initialDataSize = 0;
        ci.pInitialData = nullptr;
    }
    if (cache_ == VK_NULL_HANDLE) FG_VK_CHECK(vkCreatePipelineCache(ctx.device(), &ci, nullptr, &cache_));
    loaded_bytes_ = read_.size();
}

PipelineCache::~PipelineCache() {
    save();
    vkDestroyPipelineCache(ctx_.device(), cache_, nullptr);
}

void PipelineCache::save() noexcept {
    if (file_.empty() || cache_ == VK_NULL_HANDLE) return;
    try {
        std::size_t size = 0;
        FG_VK_CHECK(vkGetPipelineCacheData(ctx_.device(), cache_, &size, nullptr));
        std::vector<uint8_t> data(size);
        FG_VK_CHECK(vkGetPipelineCacheData(ctx_.device(), cache_, &size, data.data()));
        data.resize(size);
        if (data == read_) return; // nothing new
        if (!file_.parent_path().empty()) std::filesystem::create_directories(file_.parent_path());
        const std::vector<uint8_t> bytes = pipeline_cache_file_bytes(data);
        image::AtomicFile out(file_);
        {
            std::ofstream f(out.temp_path(), std::ios::binary | std::ios::trunc);
            f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
            if (!f) throw InputError(out.temp_path().string() + ": cannot be written");
        }
        out.commit();
        read_ = std::move(data);
    } catch (const std::exception& e) {
        warn("pipeline cache " + file_.string() + " not saved: " + e.what());
    } catch (...) {
        warn("pipeline cache " + file_.string() + " not saved");
    }
}

} // namespace fg::render
