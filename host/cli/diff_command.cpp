#include "cli/diff_command.h"

#include "core/error.h"
#include "image/compare.h"
#include "image/diff_images.h"
#include "image/flip.h"
#include "image/exr_reader.h"
#include "image/image_mean.h"

#include <cstdlib>

namespace fg::cli {

int diff_command(const std::vector<std::string>& args, std::FILE* out) {
    std::vector<std::string> files;
    image::CompareOptions options;
    std::string heatmap, side_by_side;
    int block = 1;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= args.size()) throw UsageError("diff: " + a + " needs a value");
            return args[++i];
        };
        if (a == "--hair") {
            options.mask_channel = "hairCoverage";
        } else if (a == "--alpha") {
            options.mask_alpha = true;
        } else if (a == "--threshold") {
            const std::string& v = value();
            char* end = nullptr;
            options.threshold = std::strtod(v.c_str(), &end);
            if (v.empty() || *end || !(options.threshold >= 0.0))
                throw UsageError("diff: --threshold must be a number >= 0, got '" + v + "'");
        } else if (a == "--channels") {
            options.channels.clear();
            std::string v = value(), item;
            for (char c : v + ",") {
                if (c != ',') { item += c; continue; }
                if (!item.empty()) options.channels.push_back(item);
                item.clear();
            }
        } else if (a == "--block") {
            const std::string& v = value();
            char* end = nullptr;
            const long k = std::strtol(v.c_str(), &end, 10);
            if (v.empty() || *end || k < 1 || k > 1024)
                throw UsageError("diff: --block must be an integer in [1, 1024], got '" + v + "'");
            block = static_cast<int>(k);
        } else if (a == "--heatmap") {
            heatmap = value();
        } else if (a == "--side-by-side") {
            side_by_side = value();
        } else if (a.starts_with("-")) {
            throw UsageError("diff: unknown option '" + a + "'");
        } else {
            files.push_back(a);
        }
    }
    if (files.size() < 2)
        throw UsageError("diff needs two EXR files or more: the image and the reference (several: their mean)");
    // More than one reference: independent renders of one image, compared as their mean.
    image::Image a = image::read_exr(files[0]);
    image::Image b;
    std::string b_name = files[1];
    if (files.size() == 2) {
        b = image::read_exr(files[1]);
    } else {
        std::vector<image::Image> refs;
        for (std::size_t i = 1; i < files.size(); ++i) refs.push_back(image::read_exr(files[i]));
        b = image::mean_of(refs, std::vector<std::string>(files.begin() + 1, files.end()));
        b_name = "the mean of " + std::to_string(refs.size()) + " references";
    }
    if (block > 1) { // compared at the coarser resolution, noise of independent pixels / block
        a = image::block_mean(a, block, files[0], options.mask_channel);
        b = image::block_mean(b, block, b_name, options.mask_channel);
    }
    const image::CompareResult r = image::compare_images(a, b, options, files[0], b_name);
    std::fprintf(out, "relative RMSE %.6g\nmean abs error %.6g\nmax error %.6g\n"
                      "over threshold %.6g (threshold %g)\nmean %.6g (reference %.6g)\npixels %zu\n",
                 r.relative_rmse, r.mean_abs_error, r.max_error, r.fraction_over_threshold,
                 options.threshold, r.mean_a, r.mean_b, r.pixels);
    // FLIP looks at the beauty as the preview shows it, over the whole frame (it needs every
    // pixel's neighbourhood), whatever --channels and the masks select.
    const bool beauty = a.find("R") && a.find("G") && a.find("B") && b.find("R") && b.find("G") && b.find("B");
    if (!beauty) {
        if (!heatmap.empty() || !side_by_side.empty())
            throw InputError("diff: --heatmap and --side-by-side need R, G and B in both images");
        std::fprintf(out, "FLIP mean n/a (no R, G, B)\n");
        return 0;
    }
    const image::SrgbImage sa = image::preview_srgb(a), sb = image::preview_srgb(b);
    // A block spans k pixels of the display FLIP assumes.
    const double ppd = image::flip_default_ppd() / block;
    const std::vector<float> map = image::flip_map(sa, sb, ppd);
    std::fprintf(out, "FLIP mean %.6g (LDR-FLIP of the previews, %.1f pixels per degree)\n",
                 image::flip_mean(map), ppd);
    if (!heatmap.empty()) image::write_heat_map(heatmap, a.width, a.height, map);
    if (!side_by_side.empty()) image::write_side_by_side(side_by_side, sa, sb, map);
    return 0;
}

} // namespace fg::cli
