#pragma once
// A sequence of compute passes recorded into one command buffer, each optionally timed with
// GPU timestamps, with a full compute/transfer barrier between consecutive commands (the passes
// of a render are dependent, so finer barriers would buy nothing). Submitted once, waited for.
// Consecutive passes with the same label (no other command between) are timed as one span (a
// gather split over many dispatches is one timing), so the timestamp pool bounds distinct spans,
// not dispatches; spans past the pool are listed with 0 ms.
#include "vk/one_shot.h"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fg::vk {

class Buffer;
class DescriptorSet;

struct PassTiming {
    std::string label;
    double milliseconds = 0.0; // 0 where the device has no timestamps
};

class CommandBatch {
public:
    CommandBatch(Context& ctx, const std::string& name, uint32_t max_timed_passes = 64);
    ~CommandBatch();
    CommandBatch(const CommandBatch&) = delete;
    CommandBatch& operator=(const CommandBatch&) = delete;

    // Dispatches `groups` workgroups of the set's pipeline. A non-null label times the pass (with
    // the passes of the same label right before it).
    void dispatch(const DescriptorSet& set, const void* push, uint32_t push_bytes, uint32_t groups_x,
                  uint32_t groups_y = 1, uint32_t groups_z = 1, const char* label = nullptr);
    template <class Push>
    void dispatch(const DescriptorSet& set, const Push& push, uint32_t groups_x,
                  uint32_t groups_y = 1, uint32_t groups_z = 1, const char* label = nullptr) {
        dispatch(set, &push, sizeof(Push), groups_x, groups_y, groups_z, label);
    }
    void fill(const Buffer& buffer, uint32_t value, VkDeviceSize offset = 0,
              VkDeviceSize size = VK_WHOLE_SIZE);

    void submit_and_wait();
    const std::vector<PassTiming>& timings() const { return timings_; }

private:
    void barrier();
    // Checks, binds and pushes; returns the command buffer ready for the dispatch command.
    VkCommandBuffer prepare(const DescriptorSet& set, const void* push, uint32_t push_bytes);
    void begin_pass(const char* label, const std::string& fallback);
    void end_pass();
    void close_span(); // ends the span; writes its end timestamp if it is timed
    bool in_span_ = false;   // the last command was a pass labelled timings_.back().label
    bool span_open_ = false; // ... and that span is timed: its end timestamp is still to write
    Context& ctx_;
    OneShot cmd_;
    VkQueryPool queries_ = VK_NULL_HANDLE;
    uint32_t max_timed_ = 0;
    std::vector<PassTiming> timings_;
};

// Workgroups needed to cover `items` with groups of `group_size`.
inline uint32_t group_count(uint64_t items, uint32_t group_size) {
    return static_cast<uint32_t>((items + group_size - 1) / group_size);
}

} // namespace fg::vk
