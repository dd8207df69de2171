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

Image block_mean(const Image& image, int k, const std::string& name, const std::string& mask) {
    if (k < 1 || image.width % k != 0 || image.height % k != 0)
        throw InputError(name + ": blocks of " + std::to_string(k) + "x" + std::to_string(k) + " do not tile " +
                         std::to_string(image.width) + "x" + std::to_string(image.height));
    const Channel* m = mask.empty() ? nullptr : image.find(mask);
    if (!mask.empty() && (!m || m->type == SampleType::Uint))
        throw InputError(name + ": no channel '" + mask + "' (channels: " + image.channel_list() + ")");
    const auto counts = [&](int x, int y, int i, int j) {
        return !m || m->values[image.index(x * k + i, y * k + j)] >= 1.0f;
    };
    Image out(image.width / k, image.height / k);
    for (const Channel& c : image.channels) {
        if (c.type == SampleType::Uint) continue;
        std::vector<float>& v = out.add(c.name, c.type).values;
        for (int y = 0; y < out.height; ++y)
            for (int x = 0; x < out.width; ++x) {
                double s = 0.0, all = 0.0;
                int n = 0;
                for (int j = 0; j < k; ++j)
                    for (int i = 0; i < k; ++i) {
                        const float value = c.values[image.index(x * k + i, y * k + j)];
                        all += value;
                        if (counts(x, y, i, j)) {
                            s += value;
                            ++n;
                        }
                    }
                // A block with no covered pixel is the plain mean (what a preview shows) and
                // stays out of the masked comparison (mask 0).
                float value = static_cast<float>(n > 0 ? s / double(n) : all / double(k * k));
                if (&c == m) value = n > 0 ? 1.0f : 0.0f;
                v[out.index(x, y)] = value;
            }
    }
    return out;
}

} // namespace fg::image
