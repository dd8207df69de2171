#include "scene/tfx_reader.h"

#include "scene/byte_reader.h"
#include "scene/file_bytes.h"

#include <cmath>
#include <vector>

namespace fg::scene {
namespace {

struct TfxLayout {
    uint32_t header_bytes;
    uint32_t position_offset_at; // where the positions' byte offset is stored
    uint32_t thickness_offset_at;
    uint32_t floats_per_vertex;
};

constexpr TfxLayout kV3{296, 144, 148, 3};
constexpr TfxLayout kV4{160, 12, 24, 4};

// TressFX allows 4 to 64; anything up to this is read, more is taken as a corrupt header.
constexpr uint32_t kMaxVerticesPerStrand = 1u << 16;

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

} // namespace

Groom parse_tfx(std::span<const std::byte> bytes, const std::string& source_name,
                StrandDrops* drops) {
    const ByteReader in(bytes, source_name);
    const float version = in.read<float>(0, "the version");
    const TfxLayout* layout = nullptr;
    if (version == 3.0f) layout = &kV3;
    if (version == 4.0f) layout = &kV4;
    if (!layout)
        in.fail(0, "unsupported TressFX version " + number(static_cast<double>(version)) +
                       " (reads 3 and 4)");
    in.require(0, layout->header_bytes, "the header");
    const uint32_t strands = in.read<uint32_t>(4, "the strand count");
    const uint32_t per_strand = in.read<uint32_t>(8, "the vertices per strand");
    const uint32_t pos_offset = in.read<uint32_t>(layout->position_offset_at, "the positions' offset");
    const uint32_t thick_offset =
        in.read<uint32_t>(layout->thickness_offset_at, "the thickness offset");
    if (strands == 0) in.fail(4, "the header says 0 strands");
    if (per_strand == 0 || per_strand > kMaxVerticesPerStrand)
        in.fail(8, std::to_string(per_strand) + " vertices per strand is outside [1, " +
                       std::to_string(kMaxVerticesPerStrand) + "]");
    if (pos_offset == 0) in.fail(layout->position_offset_at, "the file has no positions (offset 0)");
    if (pos_offset < layout->header_bytes)
        in.fail(layout->position_offset_at,
                "the positions' offset " + std::to_string(pos_offset) + " lies inside the " +
                    std::to_string(layout->header_bytes) + "-byte header");

    // Sizes in 64 bits, checked against the file before anything is allocated.
    const uint64_t vertices = uint64_t{strands} * per_strand;
    const uint64_t stride = 4ull * layout->floats_per_vertex;
    if (vertices * stride > bytes.size() || pos_offset + vertices * stride > bytes.size())
        in.fail(pos_offset, std::to_string(strands) + " strands x " + std::to_string(per_strand) +
                                " vertices need " + std::to_string(vertices * stride) +
                                " bytes of positions but the file ends at byte " +
                                std::to_string(bytes.size()));
    if (thick_offset != 0) {
        if (thick_offset < layout->header_bytes)
            in.fail(layout->thickness_offset_at, "the thickness offset " +
                                                     std::to_string(thick_offset) +
                                                     " lies inside the header");
        in.require(thick_offset, 4ull * strands, "the per-strand thickness array");
    }

    GroomBuilder builder(source_name);
    builder.reserve(strands, static_cast<std::size_t>(vertices));
    std::vector<glm::vec3> points(per_strand);
    std::vector<float> radii(per_strand, 1.0f);
    for (uint32_t s = 0; s < strands; ++s) {
        const uint64_t base = pos_offset + uint64_t{s} * per_strand * stride;
        for (uint32_t v = 0; v < per_strand; ++v)
            std::memcpy(&points[v], in.at(base + v * stride), sizeof(glm::vec3));
        if (thick_offset != 0) {
            const float t = in.read<float>(thick_offset + 4ull * s, "a strand thickness");
            radii.assign(per_strand, t);
        }
        builder.add_strand(points, radii);
    }
    return builder.finish(drops);
}

Groom load_tfx(const std::filesystem::path& path, StrandDrops* drops) {
    return parse_tfx(read_file_bytes(path), path.string(), drops);
}

} // namespace fg::scene
