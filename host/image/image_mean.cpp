#include "image/image_mean.h"

#include "core/error.h"

#include <cstddef>

namespace fg::image {

Image mean_of(const std::vector<Image>& images, const std::vector<std::string>& names) {
    if (images.empty()) throw InputError("mean of no images");
    const Image& first = images[0];
    Image out(first.width, first.height);
    for (const Channel& c : first.channels) {
        if (c.type == SampleType::Uint) continue;
        std::vector<double> sum(first.pixel_count(), 0.0);
        for (std::size_t i = 0; i < images.size(); ++i) {
            const Image& im = images[i];
            if (im.width != first.width || im.height != first.height)
                throw InputError(names[i] + " is " + std::to_string(im.width) + "x" + std::to_string(im.height) +
                                 ", " + names[0] + " is " + std::to_string(first.width) + "x" +
                                 std::to_string(first.height));
            const Channel* ci = im.find(c.name);
            if (!ci || ci->type == SampleType::Uint)
                throw InputError(names[i] + ": no channel '" + c.name + "' (channels: " + im.channel_list() +
                                 "), which " + names[0] + " has");
            for (std::size_t p = 0; p < sum.size(); ++p) sum[p] += ci->values[p];
        }
        std::vector<float>& v = out.add(c.name, c.type).values;
        for (std::size_t p = 0; p < sum.size(); ++p) v[p] = static_cast<float>(sum[p] / double(images.size()));
    }
    return out;
}

Image block_mean(const Image& image, int k, const std::string& name) {
    if (k < 1 || image.width % k != 0 || image.height % k != 0)
        throw InputError(name + ": blocks of " + std::to_string(k) + "x" + std::to_string(k) + " do not tile " +
                         std::to_string(image.width) + "x" + std::to_string(image.height));
    Image out(image.width / k, image.height / k);
    const double inv = 1.0 / double(k * k);
    for (const Channel& c : image.channels) {
        if (c.type == SampleType::Uint) continue;
        std::vector<float>& v = out.add(c.name, c.type).values;
        for (int y = 0; y < out.height; ++y)
            for (int x = 0; x < out.width; ++x) {
                double s = 0.0;
                for (int j = 0; j < k; ++j)
                    for (int i = 0; i < k; ++i) s += c.values[image.index(x * k + i, y * k + j)];
                v[out.index(x, y)] = static_cast<float>(s * inv);
            }
    }
    return out;
}

} // namespace fg::image
