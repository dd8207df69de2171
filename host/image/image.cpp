#include "image/image.h"

#include <stdexcept>

namespace fg::image {

const char* sample_type_name(SampleType t) {
    switch (t) {
    case SampleType::Half: return "half";
    case SampleType::Float: return "float";
    case SampleType::Uint: return "uint";
    }
    return "?";
}

Image::Image(int w, int h) : width(w), height(h) {
    if (w <= 0 || h <= 0)
        throw std::invalid_argument("image size must be positive, got " + std::to_string(w) + "x" +
                                    std::to_string(h));
}

Channel& Image::add(const std::string& name, SampleType type) {
    if (name.empty()) throw std::invalid_argument("image channel name is empty");
    if (find(name)) throw std::invalid_argument("image already has a channel '" + name + "'");
    Channel c;
    c.name = name;
    c.type = type;
    if (type == SampleType::Uint)
        c.ids.assign(pixel_count(), 0u);
    else
        c.values.assign(pixel_count(), 0.0f);
    channels.push_back(std::move(c));
    return channels.back();
}

Channel* Image::find(const std::string& name) {
    for (Channel& c : channels)
        if (c.name == name) return &c;
    return nullptr;
}

const Channel* Image::find(const std::string& name) const {
    return const_cast<Image*>(this)->find(name);
}

std::vector<float>& Image::values(const std::string& name) {
    Channel* c = find(name);
    if (!c) throw std::out_of_range("image has no channel '" + name + "' (has: " + channel_list() + ")");
    if (c->type == SampleType::Uint)
        throw std::out_of_range("image channel '" + name + "' holds uint ids, not values");
    return c->values;
}

const std::vector<float>& Image::values(const std::string& name) const {
    return const_cast<Image*>(this)->values(name);
}

std::string Image::channel_list() const {
    std::string s;
    for (const Channel& c : channels) s += (s.empty() ? "" : ", ") + c.name;
    return s.empty() ? "none" : s;
}

} // namespace fg::image
