#pragma once
// The order in which the shading cache lays out its strands' tiles (render/cache_plan.h): the
// Z-order (Morton) curve through the strands' roots, so that the gathers, which run the
// entries in tile order, 8 points of one strand to a SIMD group, go from a strand to its
// neighbours in space. Their rays then read the same voxels and skin BVH nodes one after the
// other instead of jumping across the groom (grooms list their strands in any order: the
// furball's are scattered over the sphere, a groom's children follow all of its guides). Only
// the layout changes: each entry's value depends on its strand and place alone, so the image
// is the same to the bit.
#include "render/cache_plan.h"

#include <cstdint>
#include <vector>

namespace fg::render {

// Strand indices sorted by the Morton code of their first point, quantized to 2^21 cells a side
// of the roots' box; ties, strands without points and non-finite roots in index order at the end.
std::vector<uint32_t> spatial_strand_order(const StrandGeometryView& hair);

} // namespace fg::render
