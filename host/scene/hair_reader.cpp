#include "scene/hair_reader.h"

#include "scene/byte_reader.h"
#include "scene/file_bytes.h"
#include "scene/hair_format.h"

#include <vector>

namespace fg::scene {

namespace hf = hair_format;

Groom parse_hair(std::span<const std::byte> bytes, const std::string& source_name,
                 StrandDrops* drops) {
    const ByteReader in(bytes, source_name);
    in.require(0, hf::kHeaderBytes, "the 128-byte header");
    if (std::memcmp(in.at(0), hf::kSignature, 4) != 0)
        in.fail(0, "not a .hair file (the signature is not \"HAIR\")");
    const uint32_t strands = in.read<uint32_t>(hf::kStrandCountAt, "the strand count");
    const uint32_t points = in.read<uint32_t>(hf::kPointCountAt, "the point count");
    const uint32_t flags = in.read<uint32_t>(hf::kFlagsAt, "the flags");
    const uint32_t default_segments =
        in.read<uint32_t>(hf::kDefaultSegmentsAt, "the default segment count");
    const float default_thickness =
        in.read<float>(hf::kDefaultThicknessAt, "the default thickness");
    if (flags & ~hf::kKnownFlags)
        in.fail(hf::kFlagsAt, "reserved flag bits are set (flags " + std::to_string(flags) + ")");
    if (!(flags & hf::kHasPoints)) in.fail(hf::kFlagsAt, "the file has no points array");
    if (strands == 0) in.fail(hf::kStrandCountAt, "the header says 0 strands");

    // Every array's place and size, in 64 bits, checked against the file before allocating.
    uint64_t at = hf::kHeaderBytes;
    const uint64_t segments_at = at;
    if (flags & hf::kHasSegments) at += 2ull * strands;
    const uint64_t points_at = at;
    at += 12ull * points;
    const uint64_t thickness_at = at;
    if (flags & hf::kHasThickness) at += 4ull * points;
    if (flags & hf::kHasTransparency) at += 4ull * points;
    if (flags & hf::kHasColor) at += 12ull * points;
    if (at != bytes.size())
        in.fail(at > bytes.size() ? bytes.size() : at,
                std::to_string(strands) + " strands and " + std::to_string(points) +
                    " points with flags " + std::to_string(flags) + " need " + std::to_string(at) +
                    " bytes, the file has " + std::to_string(bytes.size()));

    // The segment counts must add up to the point count.
    uint64_t total = 0;
    if (flags & hf::kHasSegments) {
        for (uint32_t s = 0; s < strands; ++s)
            total += in.read<uint16_t>(segments_at + 2ull * s, "a segment count") + 1ull;
    } else {
        total = uint64_t{strands} * (uint64_t{default_segments} + 1);
    }
    if (total != points)
        in.fail(flags & hf::kHasSegments ? segments_at : hf::kDefaultSegmentsAt,
                "the strands' segment counts give " + std::to_string(total) +
                    " points but the header says " + std::to_string(points));

    GroomBuilder builder(source_name);
    builder.reserve(strands, points);
    std::vector<glm::vec3> p;
    std::vector<float> r;
    uint64_t first = 0;
    for (uint32_t s = 0; s < strands; ++s) {
        const uint32_t n = (flags & hf::kHasSegments)
                               ? in.read<uint16_t>(segments_at + 2ull * s, "a segment count") + 1u
                               : default_segments + 1u;
        p.resize(n);
        r.resize(n);
        std::memcpy(p.data(), in.at(points_at + 12 * first), 12ull * n);
        if (flags & hf::kHasThickness)
            std::memcpy(r.data(), in.at(thickness_at + 4 * first), 4ull * n);
        else
            r.assign(n, default_thickness);
        for (float& x : r) x *= 0.5f; // thickness is a diameter
        builder.add_strand(p, r);
        first += n;
    }
    return builder.finish(drops);
}

Groom load_hair(const std::filesystem::path& path, StrandDrops* drops) {
    return parse_hair(read_file_bytes(path), path.string(), drops);
}

} // namespace fg::scene
