// Layout of the BVH test and benchmark programs (tests/bvh_*.comp): rays in, hits out. The BVH
// itself is bound at the bindings.h constants, as a render pass binds it.
#ifndef FG_BVH_TEST_LAYOUT_H
#define FG_BVH_TEST_LAYOUT_H
#include "bvh_layout.h"
#include "host_device.h"

FG_BEGIN_NAMESPACE

FG_CONST uint kBvhTestGroupSize = 64;
FG_CONST uint kBvhTestBindingRays = 40;    // storage BvhTestRay (tests); benchmark: texel RGBA32F, 2 per ray
FG_CONST uint kBvhTestBindingResults = 41; // storage BvhTestSkinResult / BvhTestHairResult; benchmark: uint per ray

FG_CONST uint kBvhTestOffsetOrigin = 1u; // BvhTestRay::flags: start at offset_ray_origin(origin, normal)

struct BvhTestRay {
    vec3 origin;
    float tmax;
    vec3 dir;
    uint flags;
    vec3 normal;
    uint ignore_strand; // hair: the strand whose segments are skipped, kBvhNoHit for none
};
FG_CHECK_SIZE(BvhTestRay, 48);
FG_CHECK_OFFSET(BvhTestRay, dir, 16);
FG_CHECK_OFFSET(BvhTestRay, normal, 32);

struct BvhTestSkinResult {
    SkinHit closest;
    uint any;
    vec3 origin; // the origin actually traced (after the offset, if asked for)
};
FG_CHECK_SIZE(BvhTestSkinResult, 32);

struct BvhTestHairResult {
    HairHit closest;
    uint any;
    vec3 origin;
};
FG_CHECK_SIZE(BvhTestHairResult, 32);

struct BvhTestPush {
    uint count;
};
FG_CHECK_SIZE(BvhTestPush, 4);

FG_END_NAMESPACE
#endif
