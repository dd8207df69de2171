// Exact culling of gather rays against the skin (host: host/bvh/direction_mask.h and
// host/render/ray_cull.cpp; GLSL: shaders/lib/ray_cull.glsl). Per strand and range of arc
// length a mask of world direction bins: a bin's bit is clear only when no ray leaving any
// shading point of the strand in that range (at s >= kRayCullMinS) in any direction of the bin
// can hit a skin triangle (proved on the host, with margins for the rays' float origin, offset
// and direction). A gather ray whose bin is clear is not traced: it would miss, so the image is
// the same to the bit. Ranges because a tip sees over the skin's horizon where the root does not.
//
// Bins: the octahedral map of the direction (u, v in [-1, 1], the lower hemisphere folded out
// to the corners) cut into kRayCullSide x kRayCullSide squares; bin = row * kRayCullSide + col,
// bit (bin & 31) of word (bin >> 5). Two RGBA32UI texels per strand and range (words 0-3,
// 4-7); range r holds s in [r, r + 1) / kRayCullRanges, the tip (s = 1) in the last.
#ifndef FG_RAY_CULL_LAYOUT_H
#define FG_RAY_CULL_LAYOUT_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

FG_CONST uint kRayCullSide = 16;
FG_CONST uint kRayCullBins = kRayCullSide * kRayCullSide;
FG_CONST uint kRayCullRanges = 4;
FG_CONST uint kRayCullTexels = 2 * kRayCullRanges; // per strand, RGBA32UI
// Shading points nearer the root than this (normalized arc length) are always traced: at the
// root a ray starts a few ulps off the skin, closer than any margin can prove a miss by.
FG_CONST float kRayCullMinS = 1.0f / 32.0f;

FG_END_NAMESPACE
#endif
