#include "bvh/segment_bvh.h"

namespace fg::bvh {

Bvh build_segment_bvh(const scene::Groom& groom, const BuildOptions& options) {
    std::vector<Aabb> bounds;
    std::vector<uint32_t> first_point;
    bounds.reserve(groom.points.size());
    first_point.reserve(groom.points.size());
    for (std::size_t s = 0; s < groom.strand_count(); ++s) {
        for (uint32_t i = groom.strand_offsets[s]; i + 1 < groom.strand_offsets[s + 1]; ++i) {
            const glm::vec3 r0(groom.radii[i]), r1(groom.radii[i + 1]);
            Aabb b;
            b.grow(groom.points[i] - r0);
            b.grow(groom.points[i] + r0);
            b.grow(groom.points[i + 1] - r1);
            b.grow(groom.points[i + 1] + r1);
            bounds.push_back(b);
            first_point.push_back(i);
        }
    }
    Bvh bvh = build_bvh(bounds, {}, options);
    for (uint32_t& p : bvh.prims) p = first_point[p];
    return bvh;
}

std::vector<uint32_t> strand_of_points(const scene::Groom& groom) {
    std::vector<uint32_t> strand(groom.points.size(), 0);
    for (std::size_t s = 0; s < groom.strand_count(); ++s)
        for (uint32_t i = groom.strand_offsets[s]; i < groom.strand_offsets[s + 1]; ++i)
            strand[i] = static_cast<uint32_t>(s);
    return strand;
}

} // namespace fg::bvh
