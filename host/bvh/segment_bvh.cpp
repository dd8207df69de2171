#include "bvh/segment_bvh.h"

#include <algorithm>

namespace fg::bvh {

namespace {

Aabb segment_box(const scene::Groom& groom, uint32_t i) {
    const glm::vec3 r0(groom.radii[i]), r1(groom.radii[i + 1]);
    Aabb b;
    b.grow(groom.points[i] - r0);
    b.grow(groom.points[i] + r0);
    b.grow(groom.points[i + 1] - r1);
    b.grow(groom.points[i + 1] + r1);
    return b;
}

// Whether build_bvh keeps the segment (its box's centre is its centroid). A run of kept
// segments is kept too: its centre's sum lo + hi lies between two members' sums.
bool kept_box(const Aabb& b) { return kept_primitive(b, b.center()); }

} // namespace

Bvh build_segment_bvh(const scene::Groom& groom, const BuildOptions& options, uint32_t chunk) {
    const uint32_t leaf = leaf_size_limit(options);
    chunk = std::clamp(chunk, 1u, leaf);
    std::vector<Aabb> bounds;
    std::vector<uint32_t> first_point, segments; // per primitive: its first segment, how many
    bounds.reserve(groom.points.size() / chunk + groom.strand_count());
    first_point.reserve(bounds.capacity());
    segments.reserve(bounds.capacity());
    for (std::size_t s = 0; s < groom.strand_count(); ++s) {
        const uint32_t end = groom.strand_offsets[s + 1];
        for (uint32_t i = groom.strand_offsets[s]; i + 1 < end;) {
            // A run ends before a segment the builder would leave out, which stays alone (and
            // is left out, as from the plain tree).
            Aabb b = segment_box(groom, i);
            uint32_t n = 1;
            if (kept_box(b))
                for (; n < chunk && i + n + 1 < end; ++n) {
                    const Aabb next = segment_box(groom, i + n);
                    if (!kept_box(next)) break;
                    b.grow(next);
                }
            bounds.push_back(b);
            first_point.push_back(i);
            segments.push_back(n);
            i += n;
        }
    }
    BuildOptions o = options;
    o.max_leaf_size = leaf / chunk;
    o.primitive_cost = options.primitive_cost * float(chunk);
    Bvh bvh = build_bvh(bounds, {}, o);
    // Each leaf's runs become their segments, in order: prims[] is in leaf order, so a leaf's
    // new range starts where the segments of the runs before it end (runs of 1: the same range).
    std::vector<uint32_t> start(bvh.prims.size() + 1, 0), prims;
    prims.reserve(groom.points.size());
    for (std::size_t k = 0; k < bvh.prims.size(); ++k) {
        start[k] = uint32_t(prims.size());
        const uint32_t c = bvh.prims[k];
        for (uint32_t j = 0; j < segments[c]; ++j) prims.push_back(first_point[c] + j);
    }
    start[bvh.prims.size()] = uint32_t(prims.size());
    for (Node& n : bvh.nodes)
        if (n.leaf()) {
            const uint32_t a = start[n.first], b = start[n.first + n.count];
            n.first = a;
            n.count = b - a;
        }
    bvh.prims = std::move(prims);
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
