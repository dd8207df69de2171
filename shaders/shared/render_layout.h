// The render pipeline's data layout, shared by the host (host/render/) and the passes
// (shaders/passes/). Pipeline overview (the nine shaders in order; a pass may take several
// dispatches, split by rays or by items, and a frame several command batches: the host reads
// the gather list's length and the pieces list back between them, docs/renderer.md):
//
//   host      strand prep (frames, N_O, h_O), per-strand cache levels and tiles (cache_plan)
//   1 visibility_skin   camera rays vs the skin BVH, closest hit   -> samples (u64 per sample)
//     skin_tiles        farthest skin depth per 8x8 tile           -> skin tiles
//   2 visibility_hair   hair segments rasterized, 64-bit atomicMin -> samples
//   3 request           each hair sample marks the cache points it reads -> requests
//   4 compact           requested cache points -> gather list (the host reads its count)
//   5 gather            cone-shell gathers per listed point        -> cache values
//     reference_gather  reference mode instead of 3-5: per sample and lobe -> reference values
//     skin_shade        skin samples gather their own rays            -> skin values
//   6 resolve           cache interpolation (two levels), skin values, pixel filter -> image
//
// A sample's visibility record packs view depth (float bits, positive so ordered as uint) in
// the high word and the primitive in the low word, so atomicMin keeps the nearest hit and breaks
// ties by primitive id: the result does not depend on the order threads run in.
#ifndef FG_RENDER_LAYOUT_H
#define FG_RENDER_LAYOUT_H
#include "bindings.h"
#include "environment_layout.h"
#include "host_device.h"

FG_BEGIN_NAMESPACE

FG_CONST uint kRenderGroupSize = 64;

// Low word of a visibility record.
FG_CONST uint kPrimitiveSkinBit = 0x80000000u; // set: skin triangle index; clear: hair point index
FG_CONST uint kPrimitiveNone = 0xffffffffu;    // with depth bits 0xffffffff: nothing was hit

// Cache entries of a culled strand (off screen, or no sample needs it).
FG_CONST uint kNoTile = 0xffffffffu;

// Descriptor bindings: bindings.h (one list for the BVHs, the environment and these passes).

// Entry k of a strand's layer table is the fur above normalized height k / (kLayerHeights - 1)
// (entry 0: the whole column). Texels (Sxx, Syy, Szz, A), (Sxy, Sxz, Syz, 0): A is the fur's
// length times diameter per unit skin area, S the mean of I - t t^T over it (weighted by
// length times diameter), and A sqrt(w^T S w) the projected area seen along w.
FG_CONST uint kLayerHeights = 9;
FG_CONST uint kLayerEntryTexels = 2;
// The layer's calibration against the traced strands (host/render/layer_calibration.h): a
// factor Omega on its optical depth per bin of normalized height (centres (k + 0.5) / H) and
// of mu = w.N_O (centres -1 + (j + 0.5) 2 / C). Texel k * C + j, RG32F, for k < H - 1:
// (Omega[k][j], Omega[k + 1][j]).
FG_CONST uint kCalibrationHeights = 4;
FG_CONST uint kCalibrationCosines = 8;
// The layer as a grid in space (occlusion.layer "grid"; host/render/occlusion_grid.h,
// lib/layer_grid.glsl): voxels in bricks of kLayerBrickSide^3 (kBindingLayerBricks: per brick
// 0 empty, else 1 + its first texel / kLayerBrickSide^3 in kBindingLayerVoxels, whose RGBA32UI
// texel per voxel packs the halves (Mxx, Myy), (Mzz, Mxy), (Mxz, Myz)). A gather ray marches
// kLayerGridSteps steps, one voxel long first, each kLayerGridGrowth times the last. At most kLayerMaxBricks bricks (1 KiB each) and
// kLayerMaxVoxelsPerAxis voxels along the box's longest side.
FG_CONST uint kLayerBrickSide = 4;
FG_CONST uint kLayerGridSteps = 12;
FG_CONST float kLayerGridGrowth = 1.2f;
FG_CONST uint kLayerMaxBricks = 32768;
FG_CONST uint kLayerMaxVoxelsPerAxis = 1024;
// The march's end at the fur's ball (lib/layer_grid.glsl layer_grid_ball_exit): its radius grows
// by kLayerBallPad voxels plus kLayerBallPadPerVoxel of the distances involved, for rounding.
FG_CONST float kLayerBallPad = 0.02f;
FG_CONST float kLayerBallPadPerVoxel = 1e-5f;

// Lobe model and occlusion mode, specialization constants of the gather and resolve passes.
FG_CONST uint kLobeConeShell = 0;
FG_CONST uint kLobeKajiyaKay = 1;
FG_CONST uint kOcclusionNone = 0;
FG_CONST uint kOcclusionVolumetric = 1;
FG_CONST uint kOcclusionRaytraced = 2;

// Specialization constant ids shared by all passes (each pass uses a subset).
FG_CONST uint kSpecHasSkin = 0;          // bool: a skin BVH is bound and traced
FG_CONST uint kSpecOcclusionMode = 1;    // kOcclusion*
FG_CONST uint kSpecLobeModel = 2;        // kLobe*
FG_CONST uint kSpecDiffuseIS = 3;        // bool: raised-triangular sampling of the diffuse lobe
FG_CONST uint kSpecSpecularIS = 4;       // bool: same for the specular lobe
FG_CONST uint kSpecHasSpecular = 5;      // bool: specular rays > 0 and Ks != 0
FG_CONST uint kSpecSkinOcclusion = 6;    // bool: gather rays test the skin BVH
FG_CONST uint kSpecEnvironmentKind = 7;  // environment kind (environment_layout.h)
FG_CONST uint kSpecReference = 8;        // bool: no cache, every sample gathers
FG_CONST uint kSpecDensityAuto = 9;     // bool: the layer's density from the groom (tables)
FG_CONST uint kSpecRayCull = 10;        // bool: gathers test the skin culling masks (ray_cull_layout.h)
FG_CONST uint kSpecNearField = 11;      // bool: the hybrid, volumetric rays trace the hair near the point
FG_CONST uint kSpecLayerGrid = 12;      // bool: the auto layer is the grid (else the column tables)
FG_CONST uint kSpecCount = 13;

// Everything the passes read that a frame fixes: camera, material, counts. Uniform buffer,
// scalar layout; vec3 + scalar pairs keep it naturally packed.
// At most this many balls inside closed skins (FrameUniforms::skin_balls): the largest are kept.
FG_CONST uint kMaxSkinBalls = 4;

struct FrameUniforms {
    vec3 eye;
    float tan_half_fov;     // tan(vertical fov / 2)
    vec3 forward;           // unit, camera looks along it
    float aspect;           // width / height
    vec3 right;             // unit
    float near_depth;       // hair closer than this (view depth) is clipped
    vec3 up;                // unit
    uint spp;               // samples per pixel (a square number: sqrt(spp)^2 strata)
    uvec2 resolution;
    uint strand_count;
    uint point_count;

    vec3 kd;
    float diffuse_th_min;   // radians
    vec3 ks;
    float diffuse_th_max;
    float specular_half_width; // radians
    float specular_shift;      // radians, added to the mirror cone's angle
    float kk_exponent;         // Kajiya-Kay specular cos^n
    uint diffuse_rays;
    uint specular_rays;
    uint skin_rays;
    float density;             // optical depth of the whole fur layer at normal incidence
    uint cache_entries;        // diffuse + specular entries in the cache pool
    vec3 skin_albedo;
    uint diffuse_entries;      // entries below this are diffuse, the rest specular
    EnvironmentParams environment;
    // 0: every shading point of a strand uses the strand's canonical samples (docs/model.md 1.6).
    // Otherwise each point draws its own samples, salted per frame: the noisy variant the
    // frame-coherence test and benchmark compare against.
    uint sample_salt;
    // Pixel samples one hair-visibility invocation draws at most (kVisibilityPieceSamples);
    // larger segments are drawn in pieces of this many (visibility_hair.comp).
    uint visibility_piece_samples;
    // The hybrid (kSpecNearField): gather rays trace the hair BVH over near_distance (scene
    // units) from the point, near_height layer thicknesses; the layer covers what lies beyond.
    float near_distance;
    float near_height;
    // The grid layer (kSpecLayerGrid): its box's low corner in the hair's coordinates, 1 / voxel
    // side, and the box in voxels (a multiple of kLayerBrickSide on each axis).
    vec3 grid_origin;
    float grid_inv_voxel;
    uvec3 grid_voxels;
    // Balls inside closed skins (host/bvh/interior_ball.h, lib/skin_balls.glsl): a gather ray
    // that enters one is blocked by the skin without a traversal. xyz centre, w radius.
    uint skin_ball_count;
    vec4 skin_balls[kMaxSkinBalls];
    // The grid layer's fur ball: in voxel units, every voxel with fur lies inside it (xyz centre,
    // w radius; host/render/occlusion_grid.h), so a march ends where its ray leaves it.
    vec4 grid_ball;
    // A ball holding every skin triangle (host/bvh/bounding_ball.h): a gather ray from outside it
    // whose line does not enter it misses the skin. w = FLT_MAX without one.
    vec4 skin_bound;
};
FG_CHECK_SIZE(FrameUniforms, 384);
FG_CHECK_OFFSET(FrameUniforms, environment, 160);
FG_CHECK_OFFSET(FrameUniforms, kd, 80);

// Per strand, camera dependent, written by the host each frame (cache_plan): RGBA32UI texel.
//   x: first diffuse entry (kNoTile when culled), y: first specular entry,
//   z: N_d | N_s << 16 (power-of-two level N; entries are k = 0..N),
//   w: packUnorm2x16(f_d, f_s) (fraction between levels N/2 and N)
struct StrandCacheTexel {
    uint diffuse_tile;
    uint specular_tile;
    uint levels;
    uint fractions;
};
FG_CHECK_SIZE(StrandCacheTexel, 16);

// Per strand, static: RGBA32UI texel. x: first point, y: point count, z: seed, w: 0.
// And RGBA32F: N_O.xyz, strand length.
// Per point, static, RGBA32F texels: (P.xyz, radius), (frame x.xyz, s), (tangent.xyz, h_O).

// The gather list: a count, then entry indices. Storage buffer. The host reads the count back
// and dispatches the gather in chunks (a progress bar, and no single submission that runs for
// minutes on a CPU device).
struct GatherListHeader {
    uint count;
    uint pad0;
    uint pad1;
    uint pad2;
};
FG_CHECK_SIZE(GatherListHeader, 16);
// The skin list (kBindingSkinList) has the same header, then the indices of the samples whose
// record is skin (skin_list.comp): skin shading runs on those only.

// What the passes did, counted on the device (storage buffer, 64-bit atomicAdd once per
// invocation, so a film-resolution reference render cannot overflow them).
struct RenderCounters {
    uint64_t gather_rays;       // rays traced by the gather pass (by resolve in reference mode)
    uint64_t skipped_rays;      // rays whose volumetric transmittance made tracing pointless
    uint64_t skin_shading_rays; // rays of the skin's own gathers (skin_shade)
    uint64_t hair_samples;      // samples that hit hair
    uint64_t skin_samples;      // samples that hit skin (counted by skin_shade)
    uint64_t diffuse_gathered;  // cache entries gathered
    uint64_t specular_gathered;
    uint64_t resolved_samples;  // samples the resolve finished: must equal the frame's samples
    uint64_t truncated_invocations;  // invocations whose loops the device cut short: must be 0
    uint64_t culled_rays;       // gather rays whose skin test the culling masks proved a miss
                                // (ray_cull_layout.h): not traced through the skin BVH
    uint64_t proved_rays;       // gather and skin shading rays a ball inside the skin proved blocked
                                // (lib/skin_balls.glsl): not traced either
};
FG_CHECK_SIZE(RenderCounters, 88);

// Rays per lobe that one gather invocation traces in one dispatch; more rays take more
// dispatches, each adding its share to the entry's running sums. Why: lavapipe (gallivm) has a
// loop limiter: one counter per SIMD group of 8 invocations, shared by every loop the shader
// runs (nested or one after another), started at 65535; once spent, every loop exits after its
// current iteration, so traversals end early and give wrong results without an error
// (measured: 1024 rays per lobe in one loop traced 61-71% of them, 2048 rays 40%). A ray costs
// up to a few hundred loop iterations (traversal steps of the slowest of 8 lanes, leaves,
// sampling), so 64 rays stay well inside. The gathers, skin shading and hair visibility check
// the budget after their last loop (fg_loop_budget_left) and count truncated_invocations; the
// renderer refuses a frame with any.
FG_CONST uint kGatherRaysPerDispatch = 64;
// Hair visibility likewise: a segment covering more pixel samples than this (an upper bound
// from its screen footprint) is drawn in pieces of at most this many (or of one pixel's spp
// samples, were spp larger), one invocation each, so a strand at the lens at 256 spp stays
// inside the budget (one sample is one loop iteration).
FG_CONST uint kVisibilityPieceSamples = 16384;

// Hair visibility's segments drawn in pieces: its first dispatch appends (segment's first
// point, pieces) for each; the host rewrites each .y to the segment's first piece (an exclusive
// prefix sum in list order) before the second dispatch, which finds every piece's segment by
// binary search. One entry per hair point is always enough.
struct BigSegmentHeader {
    uint count;
    uint pad0;
    uint pad1;
    uint pad2;
};
FG_CHECK_SIZE(BigSegmentHeader, 16);

// Screen tiles of the skin's depth bound: hair wholly behind the skin of every tile it covers
// is not rasterized at all (the back of a furball is half its segments).
FG_CONST uint kSkinTileSize = 8; // pixels per side

// One output pixel, all channels: storage buffer written by resolve.
struct PixelOut {
    vec4 beauty;       // RGB radiance, A coverage (fraction of samples that hit something)
    vec3 diffuse;      // Kd * L_d of hair (and skin diffuse)
    float depth;       // nearest view depth; +inf when empty
    vec3 specular;     // Ks * L_s
    uint strand;       // strand id at the pixel centre sample, 0xffffffff when none
    float hair_coverage; // fraction of samples on hair
    uint cache_points;  // N + 1 diffuse cache points of the centre sample's strand, 0: none
};
FG_CHECK_SIZE(PixelOut, 56);

struct PassPush {
    uint first_item;   // dispatch offset (large dispatches are split)
    uint item_count;
    uint pass_arg0;    // resolve, skin shade: group stride; gathers: first ray of this dispatch
    uint pass_arg1;    // gathers: rays per lobe in this dispatch (kGatherRaysPerDispatch);
                       // hair visibility: 1 in the dispatch of pieces (BigSegmentHeader)
};
FG_CHECK_SIZE(PassPush, 16);

FG_END_NAMESPACE
#endif
