#include "image/compare.h"

#include "core/error.h"

#include <cmath>
#include <limits>

namespace fg::image {
namespace {

const std::vector<float>& plane(const Image& image, const std::string& channel,
                                const std::string& name) {
    const Channel* c = image.find(channel);
    if (!c) throw InputError(name + ": no channel '" + channel + "' (channels: " + image.channel_list() + ")");
    if (c->type == SampleType::Uint)
        throw InputError(name + ": channel '" + channel + "' holds ids; compare them for equality");
    return c->values;
}

} // namespace

CompareResult compare_images(const Image& a, const Image& b, const CompareOptions& options,
                             const std::string& a_name, const std::string& b_name) {
    if (a.width != b.width || a.height != b.height)
        throw InputError(a_name + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                         ", " + b_name + " is " + std::to_string(b.width) + "x" + std::to_string(b.height));
    if (options.channels.empty()) throw InputError("compare: no channels selected");
    std::vector<const std::vector<float>*> pa, pb;
    for (const std::string& c : options.channels) {
        pa.push_back(&plane(a, c, a_name));
        pb.push_back(&plane(b, c, b_name));
    }
    const std::vector<float>* alpha_a = options.mask_alpha ? &plane(a, "A", a_name) : nullptr;
    const std::vector<float>* alpha_b = options.mask_alpha ? &plane(b, "A", b_name) : nullptr;
    const bool masked = !options.mask_channel.empty();
    const std::vector<float>* mask_a = masked ? &plane(a, options.mask_channel, a_name) : nullptr;
    const std::vector<float>* mask_b = masked ? &plane(b, options.mask_channel, b_name) : nullptr;

    constexpr double kInf = std::numeric_limits<double>::infinity();
    double sum_sq_diff = 0.0, sum_sq_ref = 0.0, sum_abs = 0.0, sum_a = 0.0, sum_b = 0.0;
    std::size_t over = 0;
    CompareResult r;
    for (std::size_t p = 0; p < a.pixel_count(); ++p) {
        if (alpha_a && !((*alpha_a)[p] > 0.0f) && !((*alpha_b)[p] > 0.0f)) continue;
        if (masked && !((*mask_a)[p] >= options.mask_min && (*mask_b)[p] >= options.mask_min)) continue;
        ++r.pixels;
        double pixel_max = 0.0;
        for (std::size_t c = 0; c < pa.size(); ++c) {
            const double va = (*pa[c])[p], vb = (*pb[c])[p];
            // Equal infinities (Z of empty pixels) match; NaN never does.
            double d = va == vb ? 0.0 : std::fabs(va - vb);
            if (std::isnan(d)) d = kInf;
            sum_sq_diff += d * d;
            sum_sq_ref += std::isfinite(vb) ? vb * vb : 0.0;
            sum_abs += d;
            if (std::isfinite(va) && std::isfinite(vb)) sum_a += va, sum_b += vb;
            pixel_max = std::max(pixel_max, d);
        }
        r.max_error = std::max(r.max_error, pixel_max);
        if (pixel_max > options.threshold) ++over;
    }
    if (r.pixels == 0) return r;
    r.relative_rmse = sum_sq_diff == 0.0 ? 0.0 : sum_sq_ref == 0.0 ? kInf : std::sqrt(sum_sq_diff / sum_sq_ref);
    r.mean_abs_error = sum_abs / double(r.pixels * pa.size());
    r.fraction_over_threshold = double(over) / double(r.pixels);
    r.mean_a = sum_a / double(r.pixels * pa.size());
    r.mean_b = sum_b / double(r.pixels * pa.size());
    return r;
}

} // namespace fg::image
