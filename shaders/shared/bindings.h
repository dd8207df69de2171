// Descriptor bindings (all in set 0) of the data that several passes share, named once for the
// host and GLSL. Each pass declares the subset it uses; a pipeline's host side lists the same
// constants. Ranges: 0-11 scene acceleration data (BVHs), 12 the environment
// (environment_bindings.h), 16+ the render passes' own buffers (render_layout.h). Add new
// shared bindings here, in their range, with the texel format and what one texel holds.
#ifndef FG_BINDINGS_H
#define FG_BINDINGS_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

// --- BVHs (layout: bvh_layout.h; GLSL: shaders/lib/bvh_skin.glsl, bvh_hair.glsl) ---
FG_CONST uint kBindingSkinNodes = 0;      // samplerBuffer RGBA32F, kBvhNodeTexels per node
FG_CONST uint kBindingSkinTriangles = 1;  // samplerBuffer RGBA32F, kSkinTriangleTexels per triangle
FG_CONST uint kBindingHairNodes = 2;      // samplerBuffer RGBA32F, kBvhNodeTexels per node
FG_CONST uint kBindingHairSegments = 3;   // samplerBuffer RGBA32F, kHairSegmentTexels per segment
FG_CONST uint kBindingHairSegmentIds = 4; // usamplerBuffer RG32UI, one per segment: id, strand
// Skin culling masks of the gather rays (ray_cull_layout.h; GLSL: shaders/lib/ray_cull.glsl)
FG_CONST uint kBindingRayCull = 5;        // usamplerBuffer RGBA32UI, kRayCullTexels per strand

FG_END_NAMESPACE
#endif
