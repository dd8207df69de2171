#include "vk/buffer.h"

#include "core/error.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/one_shot.h"

#include <algorithm>
#include <cstring>
#include <utility>

namespace fg::vk {
namespace {

uint32_t find_memory_type(const VkPhysicalDeviceMemoryProperties& mem, uint32_t allowed,
                          VkMemoryPropertyFlags required) {
    for (uint32_t i = 0; i < mem.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (mem.memoryTypes[i].propertyFlags & required) == required)
            return i;
    return UINT32_MAX;
}

} // namespace

Buffer::Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               const std::string& name)
    : ctx_(&ctx), size_(size), name_(name) {
    if (size == 0) throw DeviceError("buffer '" + name + "' would be empty (a zero-size buffer is a bug)");
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = size;
    bci.usage = usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    FG_VK_CHECK(vkCreateBuffer(ctx.device(), &bci, nullptr, &buffer_));
    ctx.set_name(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<uint64_t>(buffer_), name);

    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(ctx.device(), buffer_, &req);
    const auto& mem = ctx.memory_properties();
    constexpr VkMemoryPropertyFlags kHost =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = UINT32_MAX;
    if (use == MemoryUse::Device) {
        // Device-local and mappable first (UMA: no staging), then plain device-local.
        type = find_memory_type(mem, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | kHost);
        if (type == UINT32_MAX)
            type = find_memory_type(mem, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    } else {
        type = find_memory_type(mem, req.memoryTypeBits, kHost | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
        if (type == UINT32_MAX) type = find_memory_type(mem, req.memoryTypeBits, kHost);
    }
    if (type == UINT32_MAX) {
        release();
        throw DeviceError("no suitable memory type for buffer '" + name + "'");
    }
    VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    mai.allocationSize = req.size;
    mai.memoryTypeIndex = type;
    VkResult r = vkAllocateMemory(ctx.device(), &mai, nullptr, &memory_);
    if (r != VK_SUCCESS) {
        release();
        if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
            throw DeviceError("out of device memory allocating " + std::to_string(req.size >> 20) +
                              " MiB for buffer '" + name + "' (" +
                              std::to_string(ctx.allocated_bytes() >> 20) +
                              " MiB already allocated)");
        FG_VK_CHECK(r);
    }
    allocation_size_ = req.size;
    ctx.track_allocation(static_cast<int64_t>(allocation_size_));
    ctx.set_name(VK_OBJECT_TYPE_DEVICE_MEMORY, reinterpret_cast<uint64_t>(memory_), name + " memory");
    FG_VK_CHECK(vkBindBufferMemory(ctx.device(), buffer_, memory_, 0));
    if ((mem.memoryTypes[type].propertyFlags & kHost) == kHost)
        FG_VK_CHECK(vkMapMemory(ctx.device(), memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer::~Buffer() { release(); }

void Buffer::release() {
    if (!ctx_) return;
    if (mapped_) vkUnmapMemory(ctx_->device(), memory_);
    if (buffer_) vkDestroyBuffer(ctx_->device(), buffer_, nullptr);
    if (memory_) {
        vkFreeMemory(ctx_->device(), memory_, nullptr);
        ctx_->track_allocation(-static_cast<int64_t>(allocation_size_));
    }
    mapped_ = nullptr;
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    ctx_ = nullptr;
}

Buffer::Buffer(Buffer&& o) noexcept { *this = std::move(o); }

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this == &o) return *this;
    release();
    ctx_ = std::exchange(o.ctx_, nullptr);
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(o.size_, 0);
    allocation_size_ = std::exchange(o.allocation_size_, 0);
    mapped_ = std::exchange(o.mapped_, nullptr);
    name_ = std::move(o.name_);
    return *this;
}

void Buffer::upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (bytes == 0) return;
    if (offset + bytes > size_)
        throw DeviceError("upload of " + std::to_string(bytes) + " bytes at " +
                          std::to_string(offset) + " overruns buffer '" + name_ + "' (" +
                          std::to_string(size_) + " bytes)");
    if (mapped_) {
        std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
        return;
    }
    Buffer staging(*ctx_, bytes, 0, MemoryUse::Readback, name_ + " staging");
    std::memcpy(staging.mapped_, data, bytes);
    OneShot cmd(*ctx_, "upload " + name_);
    VkBufferCopy region{0, offset, bytes};
    vkCmdCopyBuffer(cmd.buffer(), staging.buffer_, buffer_, 1, &region);
    cmd.submit_and_wait();
}

void Buffer::download(void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
    if (bytes == 0) return;
    if (offset + bytes > size_)
        throw DeviceError("download of " + std::to_string(bytes) + " bytes at " +
                          std::to_string(offset) + " overruns buffer '" + name_ + "'");
    if (mapped_) {
        std::memcpy(data, static_cast<const char*>(mapped_) + offset, bytes);
        return;
    }
    Buffer staging(*ctx_, bytes, 0, MemoryUse::Readback, name_ + " readback");
    OneShot cmd(*ctx_, "download " + name_);
    VkBufferCopy region{offset, 0, bytes};
    vkCmdCopyBuffer(cmd.buffer(), buffer_, staging.buffer_, 1, &region);
    cmd.submit_and_wait();
    std::memcpy(data, staging.mapped_, bytes);
}

uint32_t texel_size(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32_SINT:
    case VK_FORMAT_R32_SFLOAT: return 4;
    case VK_FORMAT_R32G32_UINT:
    case VK_FORMAT_R32G32_SFLOAT: return 8;
    case VK_FORMAT_R32G32B32A32_UINT:
    case VK_FORMAT_R32G32B32A32_SINT:
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    case VK_FORMAT_R16G16B16A16_SFLOAT: return 8;
    default: throw DeviceError("texel_size: format not used by furgather");
    }
}

TexelView::TexelView(Context& ctx, const Buffer& buffer, VkFormat format, const std::string& name)
    : ctx_(&ctx), format_(format) {
    const uint64_t texels = buffer.size() / texel_size(format);
    if (texels > ctx.info().limits.maxTexelBufferElements)
        throw DeviceError("texel buffer '" + name + "' holds " + std::to_string(texels) +
                          " texels, more than the device's maxTexelBufferElements (" +
                          std::to_string(ctx.info().limits.maxTexelBufferElements) + ")");
    VkBufferViewCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    ci.buffer = buffer.handle();
    ci.format = format;
    ci.offset = 0;
    ci.range = texels * texel_size(format);
    FG_VK_CHECK(vkCreateBufferView(ctx.device(), &ci, nullptr, &view_));
    ctx.set_name(VK_OBJECT_TYPE_BUFFER_VIEW, reinterpret_cast<uint64_t>(view_), name);
}

TexelView::~TexelView() {
    if (ctx_ && view_) vkDestroyBufferView(ctx_->device(), view_, nullptr);
}

TexelView::TexelView(TexelView&& o) noexcept
    : ctx_(std::exchange(o.ctx_, nullptr)), view_(std::exchange(o.view_, VK_NULL_HANDLE)),
      format_(std::exchange(o.format_, VK_FORMAT_UNDEFINED)) {}

TexelView& TexelView::operator=(TexelView&& o) noexcept {
    if (this == &o) return *this;
    if (ctx_ && view_) vkDestroyBufferView(ctx_->device(), view_, nullptr);
    ctx_ = std::exchange(o.ctx_, nullptr);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    format_ = std::exchange(o.format_, VK_FORMAT_UNDEFINED);
    return *this;
}

} // namespace fg::vk

namespace fg::vk {

TexelBuffer TexelBuffer::allocate(Context& ctx, std::size_t bytes, VkFormat format,
                                  const std::string& name, VkBufferUsageFlags extra_usage) {
    TexelBuffer t;
    t.buffer = Buffer(ctx, std::max(bytes, std::size_t(texel_size(format))),
                      VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | extra_usage, MemoryUse::Device, name);
    t.view = TexelView(ctx, t.buffer, format, name + " view");
    return t;
}

TexelBuffer TexelBuffer::create(Context& ctx, const void* data, std::size_t bytes, VkFormat format,
                                const std::string& name, VkBufferUsageFlags extra_usage) {
    const std::size_t texel = texel_size(format);
    const std::size_t size = std::max(bytes, texel);
    TexelBuffer t;
    t.buffer = Buffer(ctx, size, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | extra_usage,
                      MemoryUse::Device, name);
    if (bytes) {
        t.buffer.upload(data, bytes);
    } else {
        const std::vector<char> zero(texel, 0);
        t.buffer.upload(zero.data(), texel);
    }
    t.view = TexelView(ctx, t.buffer, format, name + " view");
    return t;
}

} // namespace fg::vk
