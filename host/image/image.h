#pragma once
// A planar image: one plane per channel, named as in OpenEXR ("R", "diffuse.G", "Z", "id"),
// row-major, row 0 at the top. Each channel also says how it is stored in a file (half or
// float for colour-like data, uint for ids), so the EXR writer needs nothing else.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace fg::image {

enum class SampleType { Half, Float, Uint };

const char* sample_type_name(SampleType t); // "half", "float", "uint"

struct Channel {
    std::string name;
    SampleType type = SampleType::Half;
    std::vector<float> values;  // width * height samples when type is Half or Float, else empty
    std::vector<uint32_t> ids;  // width * height samples when type is Uint, else empty
};

struct Image {
    int width = 0;
    int height = 0;
    // In the order they were added (files sort them by name). A deque, so the reference add()
    // returns stays valid while more channels are added.
    std::deque<Channel> channels;

    Image() = default;
    Image(int w, int h); // throws std::invalid_argument unless w, h > 0

    std::size_t pixel_count() const { return std::size_t(width) * std::size_t(height); }
    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }

    // Adds a zero-filled channel; throws std::invalid_argument if the name is taken or empty.
    Channel& add(const std::string& name, SampleType type);
    Channel* find(const std::string& name);
    const Channel* find(const std::string& name) const;
    // The float plane of a Half or Float channel; throws std::out_of_range naming the channel
    // when it is missing or is a Uint channel.
    std::vector<float>& values(const std::string& name);
    const std::vector<float>& values(const std::string& name) const;
    // "R, G, B" (for messages).
    std::string channel_list() const;
};

} // namespace fg::image
