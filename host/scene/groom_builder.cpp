#include "scene/groom_builder.h"

#include "core/error.h"
#include "core/finite.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fg::scene {
namespace {


void append_count(std::string& out, std::size_t n, const char* why) {
    if (n == 0) return;
    if (!out.empty()) out += ", ";
    out += std::to_string(n) + (n == 1 ? " strand (" : " strands (") + why + ")";
}

} // namespace

std::string StrandDrops::summary() const {
    std::string s;
    append_count(s, single_point, "single point");
    append_count(s, zero_length, "zero length");
    append_count(s, non_finite, "non-finite or negative values");
    return s;
}

GroomBuilder::GroomBuilder(std::string source) {
    groom_.source = std::move(source);
    groom_.strand_offsets.push_back(0);
}

void GroomBuilder::reserve(std::size_t strands, std::size_t points) {
    groom_.strand_offsets.reserve(strands + 1);
    groom_.points.reserve(points);
    groom_.radii.reserve(points);
}

bool GroomBuilder::add_strand(std::span<const glm::vec3> points, std::span<const float> radii) {
    for (std::size_t i = 0; i < points.size(); ++i) {
        const bool bad_radius = !radii.empty() && !(std::isfinite(radii[i]) && radii[i] >= 0.0f);
        if (!finite(points[i]) || bad_radius) {
            ++drops_.non_finite;
            return false;
        }
    }
    if (points.size() < 2) {
        ++drops_.single_point;
        return false;
    }
    const std::size_t start = groom_.points.size();
    if (points.size() > std::numeric_limits<uint32_t>::max() - start)
        throw InputError(groom_.source + ": more than 2^32 points in one groom");
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (groom_.points.size() > start && groom_.points.back() == points[i]) continue;
        groom_.points.push_back(points[i]);
        groom_.radii.push_back(radii.empty() ? 0.0f : radii[i]);
    }
    if (groom_.points.size() - start < 2) {
        groom_.points.resize(start);
        groom_.radii.resize(start);
        ++drops_.zero_length;
        return false;
    }
    groom_.strand_offsets.push_back(static_cast<uint32_t>(groom_.points.size()));
    return true;
}

Groom GroomBuilder::finish(StrandDrops* drops) {
    groom_.dropped_strands = drops_.total();
    if (drops) *drops = drops_;
    if (groom_.strand_count() == 0) {
        const std::string why = drops_.summary();
        throw InputError(groom_.source + ": no usable strands" +
                         (why.empty() ? std::string() : " (dropped " + why + ")"));
    }
    groom_.points.shrink_to_fit();
    groom_.radii.shrink_to_fit();
    return std::move(groom_);
}

} // namespace fg::scene
