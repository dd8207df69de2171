#pragma once
// Device buffers with their memory, and texel-buffer views over them. On a device whose
// device-local memory is also host-visible and coherent (lavapipe, UMA GPUs) a buffer is mapped
// and written in place; elsewhere uploads and readbacks go through a staging buffer.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fg::vk {

class Context;

enum class MemoryUse {
    Device,   // read and written by shaders; host access through staging where needed
    Readback, // host-visible, written by copies, read by the host
};

class Buffer {
public:
    Buffer() = default;
    Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
           const std::string& name);
    ~Buffer();
    Buffer(Buffer&& o) noexcept;
    Buffer& operator=(Buffer&& o) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    const std::string& name() const { return name_; }
    bool valid() const { return buffer_ != VK_NULL_HANDLE; }

    // Host -> buffer at `offset` (staging when the memory is not mappable). Waits for the copy.
    void upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    template <class T> void upload(std::span<const T> data) {
        upload(data.data(), data.size_bytes());
    }
    // Buffer -> host. Waits for the copy; the caller must have waited for writing shaders.
    void download(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;
    template <class T> std::vector<T> download_all() const {
        std::vector<T> out(static_cast<std::size_t>(size_ / sizeof(T)));
        download(out.data(), out.size() * sizeof(T));
        return out;
    }

private:
    void release();
    Context* ctx_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    VkDeviceSize allocation_size_ = 0;
    void* mapped_ = nullptr;
    std::string name_;
};

// A uniform texel buffer view: texelFetch on a (u|i)samplerBuffer, which lavapipe reads about 7x
// faster than a storage buffer (docs/model.md section 3). The whole view must fit
// maxTexelBufferElements.
class TexelView {
public:
    TexelView() = default;
    TexelView(Context& ctx, const Buffer& buffer, VkFormat format, const std::string& name);
    ~TexelView();
    TexelView(TexelView&& o) noexcept;
    TexelView& operator=(TexelView&& o) noexcept;
    TexelView(const TexelView&) = delete;
    TexelView& operator=(const TexelView&) = delete;
    VkBufferView handle() const { return view_; }
    VkFormat format() const { return format_; }

private:
    Context* ctx_ = nullptr;
    VkBufferView view_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
};

// A read-mostly array behind a uniform texel buffer view: the common case for scene data.
struct TexelBuffer {
    Buffer buffer;
    TexelView view;
    // Uploads `bytes` (at least one texel: an empty array gets one zero texel, since every
    // binding must hold a valid view). `extra_usage` adds e.g. STORAGE for buffers a pass writes.
    static TexelBuffer create(Context& ctx, const void* data, std::size_t bytes, VkFormat format,
                              const std::string& name, VkBufferUsageFlags extra_usage = 0);
    // An uninitialized buffer of `bytes` with its view: for arrays a pass writes (storage,
    // through `extra_usage`) and later passes read as texels.
    static TexelBuffer allocate(Context& ctx, std::size_t bytes, VkFormat format,
                                const std::string& name, VkBufferUsageFlags extra_usage);
    template <class T>
    static TexelBuffer create(Context& ctx, std::span<const T> data, VkFormat format,
                              const std::string& name, VkBufferUsageFlags extra_usage = 0) {
        return create(ctx, data.data(), data.size_bytes(), format, name, extra_usage);
    }
};

// Bytes per texel of the formats furgather uses for texel buffers.
uint32_t texel_size(VkFormat format);

} // namespace fg::vk
