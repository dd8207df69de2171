#include "stress/frame_checks.h"

#include <cmath>
#include <sstream>

namespace fg::test::stress {

std::vector<std::string> check_frame(const render::Frame& frame, const FrameBounds& b,
                                     std::size_t limit) {
    std::vector<std::string> problems;
    auto fail = [&](uint32_t x, uint32_t y, const char* what, double value, double bound) {
        if (problems.size() >= limit) return;
        std::ostringstream s;
        s.precision(9);
        s << "pixel (" << x << ", " << y << ") " << what << " = " << value;
        if (!std::isnan(bound)) s << " (bound " << bound << ")";
        problems.push_back(s.str());
    };
    const double spp = double(b.spp);
    uint64_t hair_samples = 0, covered_samples = 0;
    for (uint32_t y = 0; y < frame.height; ++y)
        for (uint32_t x = 0; x < frame.width; ++x) {
            const gpu::PixelOut& p = frame.pixels[std::size_t(y) * frame.width + x];
            const double cov = p.beauty.a, hair = p.hair_coverage;
            // Coverage: k / spp for whole k, hair within it.
            const double k_cov = cov * spp, k_hair = hair * spp;
            if (!std::isfinite(cov) || cov < 0.0 || cov > 1.0 || std::abs(k_cov - std::round(k_cov)) > 1e-3)
                fail(x, y, "coverage", cov, std::nan(""));
            if (!std::isfinite(hair) || hair < 0.0 || hair > cov + 1e-6 ||
                std::abs(k_hair - std::round(k_hair)) > 1e-3)
                fail(x, y, "hair coverage", hair, cov);
            covered_samples += uint64_t(std::llround(k_cov));
            hair_samples += uint64_t(std::llround(k_hair));
            const double skin = std::max(0.0, cov - hair);
            const char* names[3] = {"R", "G", "B"};
            for (int c = 0; c < 3; ++c) {
                const double L = b.environment_max[c];
                const double beauty_max = L * ((1.0 - cov) + hair * (b.kd[c] + b.ks[c]) + skin * b.skin_albedo[c]);
                const double diffuse_max = L * (hair * b.kd[c] + skin * b.skin_albedo[c]);
                const double specular_max = L * hair * b.ks[c];
                const struct {
                    const char* channel;
                    double value, bound;
                } checks[] = {{"beauty", p.beauty[c], beauty_max},
                              {"diffuse", p.diffuse[c], diffuse_max},
                              {"specular", p.specular[c], specular_max}};
                for (const auto& ch : checks) {
                    const std::string what = std::string(ch.channel) + "." + names[c];
                    if (!std::isfinite(ch.value) || ch.value < 0.0 ||
                        ch.value > ch.bound * (1.0 + kRadianceSlack) + 1e-30)
                        fail(x, y, what.c_str(), ch.value, ch.bound);
                }
            }
            // Depth: +inf exactly where nothing was hit, else finite and positive.
            const bool empty = k_cov < 0.5;
            if (empty ? !(std::isinf(p.depth) && p.depth > 0) : !(std::isfinite(p.depth) && p.depth > 0))
                fail(x, y, "depth", p.depth, std::nan(""));
            if (p.strand != 0xffffffffu && (p.strand >= b.strands || hair <= 0.0))
                fail(x, y, "strand id", double(p.strand), double(b.strands));
        }
    const gpu::RenderCounters& n = frame.stats.counters;
    if (n.hair_samples != hair_samples || n.hair_samples + n.skin_samples != covered_samples) {
        std::ostringstream s;
        s << "counters: " << n.hair_samples << " hair + " << n.skin_samples
          << " skin samples, the pixels hold " << hair_samples << " hair of " << covered_samples
          << " covered";
        problems.push_back(s.str());
    }
    return problems;
}

} // namespace fg::test::stress
