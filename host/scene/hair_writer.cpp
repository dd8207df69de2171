#include "scene/hair_writer.h"

#include "core/error.h"
#include "scene/hair_format.h"

#include <algorithm>
#include <cstring>
#include <fstream>

namespace fg::scene {

namespace hf = hair_format;

namespace {

template <class T> void put(std::vector<std::byte>& out, std::size_t at, const T& v) {
    std::memcpy(out.data() + at, &v, sizeof(T));
}

template <class T> void append(std::vector<std::byte>& out, const T* data, std::size_t count) {
    const std::size_t at = out.size();
    out.resize(at + sizeof(T) * count);
    if (count) std::memcpy(out.data() + at, data, sizeof(T) * count);
}

} // namespace

std::vector<std::byte> serialize_hair(const Groom& groom, const std::string& info) {
    const std::size_t strands = groom.strand_count();
    const std::size_t points = groom.points.size();
    if (strands == 0) throw InputError(groom.source + ": a .hair file needs at least one strand");
    if (points > UINT32_MAX || strands > UINT32_MAX)
        throw InputError(groom.source + ": too many points for a .hair file");
    std::vector<uint16_t> segments(strands);
    for (std::size_t s = 0; s < strands; ++s) {
        const std::size_t n = groom.point_count(s);
        if (n < 1 || n - 1 > UINT16_MAX)
            throw InputError(groom.source + ": strand " + std::to_string(s) + " has " +
                             std::to_string(n) + " points; a .hair strand holds 1 to 65,536");
        segments[s] = static_cast<uint16_t>(n - 1);
    }
    const bool same_segments =
        std::all_of(segments.begin(), segments.end(), [&](uint16_t n) { return n == segments[0]; });
    const bool has_radii = groom.radii.size() == points;
    const bool same_radius =
        !has_radii || std::all_of(groom.radii.begin(), groom.radii.end(),
                                  [&](float r) { return r == groom.radii[0]; });

    uint32_t flags = hf::kHasPoints;
    if (!same_segments) flags |= hf::kHasSegments;
    if (!same_radius) flags |= hf::kHasThickness;

    std::vector<std::byte> out(hf::kHeaderBytes, std::byte{0});
    std::memcpy(out.data(), hf::kSignature, 4);
    put(out, hf::kStrandCountAt, static_cast<uint32_t>(strands));
    put(out, hf::kPointCountAt, static_cast<uint32_t>(points));
    put(out, hf::kFlagsAt, flags);
    put(out, hf::kDefaultSegmentsAt, static_cast<uint32_t>(segments[0]));
    put(out, hf::kDefaultThicknessAt, has_radii && points ? 2.0f * groom.radii[0] : 0.0f);
    put(out, hf::kDefaultTransparencyAt, 0.0f);
    const float white[3] = {1.0f, 1.0f, 1.0f};
    std::memcpy(out.data() + hf::kDefaultColorAt, white, sizeof white);
    std::memcpy(out.data() + hf::kInfoAt, info.data(), std::min(info.size(), hf::kInfoBytes));

    if (flags & hf::kHasSegments) append(out, segments.data(), segments.size());
    append(out, reinterpret_cast<const float*>(groom.points.data()), 3 * points);
    if (flags & hf::kHasThickness) {
        std::vector<float> thickness(points);
        for (std::size_t i = 0; i < points; ++i) thickness[i] = 2.0f * groom.radii[i];
        append(out, thickness.data(), thickness.size());
    }
    return out;
}

void write_hair(const std::filesystem::path& path, const Groom& groom, const std::string& info) {
    const std::vector<std::byte> bytes = serialize_hair(groom, info);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw InputError(path.string() + ": cannot write");
}

} // namespace fg::scene
