// GPU layout of the skin and hair BVHs, byte by byte, for the host packer (host/bvh/bvh_pack.h)
// and the GLSL traversals (shaders/lib/bvh_skin.glsl, bvh_hair.glsl). Everything is read-only
// and lives in uniform texel buffers of 16-byte texels (texelFetch), which lavapipe reads about
// 7x faster than storage buffers (docs/model.md section 3); integers in the primitives' float
// channels travel as raw bits (floatBitsToUint), the grid's floats in the nodes' integer ones
// likewise. Texels per traversal step, the cost that bounds lavapipe: a node step fetches 2
// and tests two boxes, a triangle 3, a segment 2.
//
// Node buffer (RGBA32UI): the grid (BvhGridGpu, kBvhGridTexels = 2 texels), then the nodes, node
// n at texel kBvhGridTexels + kBvhNodeTexels n. Node 0 is the root.
//   grid texel 0  bytes  0-11  origin.xyz (f32 bits)
//        texel 1  bytes 16-27  cell.xyz   (f32 bits)
// Node (kBvhNodeTexels = 2 texels, 32 bytes): one inner node of the binary BVH, holding the
// boxes of both children so one step decides both, and the order to visit them in.
//   texel 0  bytes  0-11  left child box: six u16 grid coordinates q, in the words
//                         lo.x | lo.y << 16, lo.z | hi.x << 16, hi.y | hi.z << 16
//            bytes 12-15  left child ref (u32: see below)
//   texel 1  bytes 16-31  the right child's, the same way
// A coordinate decodes as origin + q * cell (per axis; lib/bvh_traverse.glsl), a float
// multiply and add. The packer (host/bvh/bvh_pack.h) picks each q so that every evaluation a
// device may make (fused or not, rounding to nearest or toward zero, a tiny result flushed to
// zero; origin and cell are normal floats or zero) gives a box holding the child's exact box, so
// the traversal visits every subtree the exact boxes would (a few more): any-hit answers and
// closest distances are the same. The visit order follows the decoded boxes, so at an exact tie
// of distances another primitive may be reported (no render here changed). A top coordinate may
// decode to +inf (the slab test takes it); bounds wider than a float cell can span are refused.
// Half the texels of 32-bit boxes: node memory halves (with float boxes the node fetches were
// a fifth of the traversals' time on lavapipe; docs/benchmarks.md, "BVH nodes in two texels").
// A child ref with kBvhLeafBit clear is the index of another node; with it set, the child is
// a leaf of primitives stored consecutively in leaf order: bits 26-29 of the ref hold their
// count and bits 0-25 the first one, so the traversal (and its stack) carries a child as this
// one word, as it is fetched. A BVH that is a single leaf (or empty) gets one node whose right
// child is an empty leaf (count 0), so traversal needs no special case.
//
// Skin triangle (kSkinTriangleTexels = 3 texels, 48 bytes), in leaf order:
//   texel 0  bytes  0-11  v0.xyz (f32)   bytes 12-15  triangle index in the mesh (u32 bits)
//   texel 1  bytes 16-27  v1.xyz         bytes 28-31  0
//   texel 2  bytes 32-43  v2.xyz         bytes 44-47  0
// Vertices rather than edges: the watertight test needs each vertex relative to the origin.
//
// Hair segment (kHairSegmentTexels = 2 texels, 32 bytes), in leaf order, a round cone:
//   texel 0  bytes  0-11  p0.xyz   bytes 12-15  r0 (f32)
//   texel 1  bytes 16-27  p1.xyz   bytes 28-31  r1
// and, in the separate RG32UI buffer at the same index (8 bytes, fetched only for a hit):
//   bytes 0-3  segment id: index of p0 in the groom's points (p1 is the next point)
//   bytes 4-7  strand index
//
// Limits: every buffer stays within maxTexelBufferElements (2^27 texels on lavapipe, the
// Vulkan minimum is 2^16: the packer checks the device's value), i.e. up to 2^26 - 1 nodes,
// 44.7M triangles or 2^26 segments. The builder bounds the depth to kBvhStackSize, the size
// of the traversal's local stack.
#ifndef FG_BVH_LAYOUT_H
#define FG_BVH_LAYOUT_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

FG_CONST uint kBvhGridTexels = 2;
FG_CONST uint kBvhNodeTexels = 2;
FG_CONST uint kBvhGridSteps = 65535; // the largest grid coordinate q
FG_CONST uint kSkinTriangleTexels = 3;
FG_CONST uint kHairSegmentTexels = 2;
FG_CONST uint kBvhLeafBit = 0x80000000u;
FG_CONST uint kBvhStackSize = 64;
FG_CONST uint kBvhNoHit = 0xffffffffu; // primitive of a miss; also "ignore no strand"
// A leaf ref's fields: at most 15 primitives, all below 2^26. The builder's leaves are at most
// BuildOptions::max_leaf_size.
FG_CONST uint kBvhLeafCountShift = 26;
FG_CONST uint kBvhLeafFirstMask = 0x03ffffffu;
FG_CONST uint kBvhMaxLeafSize = 15;
FG_CONST uint kBvhMaxPrimitives = 1u << 26;

// Host mirrors of the texels above, for packing (GLSL reads texels, not these structs).
struct BvhGridGpu {
    vec3 origin;
    uint pad0;
    vec3 cell;
    uint pad1;
};
FG_CHECK_SIZE(BvhGridGpu, 32);
FG_CHECK_OFFSET(BvhGridGpu, cell, 16);

struct BvhNodeGpu {
    uvec3 left_box; // lo.x | lo.y << 16, lo.z | hi.x << 16, hi.y | hi.z << 16
    uint left_ref;
    uvec3 right_box;
    uint right_ref;
};
FG_CHECK_SIZE(BvhNodeGpu, 32);
FG_CHECK_OFFSET(BvhNodeGpu, left_ref, 12);
FG_CHECK_OFFSET(BvhNodeGpu, right_box, 16);
FG_CHECK_OFFSET(BvhNodeGpu, right_ref, 28);

struct SkinTriangleGpu {
    vec3 v0;
    uint triangle;
    vec3 v1;
    uint pad1;
    vec3 v2;
    uint pad2;
};
FG_CHECK_SIZE(SkinTriangleGpu, 48);
FG_CHECK_OFFSET(SkinTriangleGpu, triangle, 12);
FG_CHECK_OFFSET(SkinTriangleGpu, v1, 16);
FG_CHECK_OFFSET(SkinTriangleGpu, v2, 32);

struct HairSegmentGpu {
    vec3 p0;
    float r0;
    vec3 p1;
    float r1;
};
FG_CHECK_SIZE(HairSegmentGpu, 32);
FG_CHECK_OFFSET(HairSegmentGpu, r0, 12);
FG_CHECK_OFFSET(HairSegmentGpu, p1, 16);
FG_CHECK_OFFSET(HairSegmentGpu, r1, 28);

struct HairSegmentIdGpu {
    uint segment;
    uint strand;
};
FG_CHECK_SIZE(HairSegmentIdGpu, 8);

// What the traversals return (scalar layout where a pass stores them).
struct SkinHit {
    float t;          // in (0, tmax), units of |dir|; tmax on a miss
    uint triangle;    // mesh triangle index, kBvhNoHit on a miss
    vec2 barycentric; // weights of the triangle's 2nd and 3rd vertex
};
FG_CHECK_SIZE(SkinHit, 16);

struct HairHit {
    float t;
    uint segment; // index of the segment's first point in the groom, kBvhNoHit on a miss
    uint strand;
    float s;      // in [0, 1] along the segment
};
FG_CHECK_SIZE(HairHit, 16);

FG_END_NAMESPACE
#endif
