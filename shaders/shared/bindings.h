// Every descriptor binding of the renderer (set 0), declared once for the host and GLSL: the
// X-macro list FG_BINDINGS, one line a binding, (name, index, kind, texel format). Both sides
// expand it into constants kBinding<Name>; the host also into a table of descriptor types and
// texel formats (binding_info below), from which the passes' descriptor layouts, the resource
// table's checks and the texel views' formats come. A pass's GLSL declares the subset it uses.
// Adding a binding: one line here, then the GLSL that declares it and the host code that fills
// it (ResourceTable::set).
//   kind   TEXEL    uniform texel buffer (GLSL samplerBuffer / usamplerBuffer, texelFetch)
//          STORAGE  storage buffer (scalar block layout)
//          UNIFORM  uniform buffer
//   format the texel view's VkFormat without VK_FORMAT_ (TEXEL only; UNDEFINED otherwise)
// Ranges: 0-11 scene acceleration data (BVHs; layout: bvh_layout.h; GLSL: lib/bvh_skin.glsl,
// bvh_hair.glsl), 12 the environment (environment_layout.h), 16+ the render passes' buffers
// (render_layout.h).
#ifndef FG_BINDINGS_H
#define FG_BINDINGS_H
#include "host_device.h"

// clang-format off
#define FG_BINDINGS(X)                                                                             \
    X(SkinNodes,        0, TEXEL,   R32G32B32A32_UINT)   /* the grid, kBvhNodeTexels per node */ \
    X(SkinTriangles,    1, TEXEL,   R32G32B32A32_SFLOAT) /* kSkinTriangleTexels per triangle   */ \
    X(HairNodes,        2, TEXEL,   R32G32B32A32_UINT)   /* the grid, kBvhNodeTexels per node */ \
    X(HairSegments,     3, TEXEL,   R32G32B32A32_SFLOAT) /* kHairSegmentTexels per segment     */ \
    X(HairSegmentIds,   4, TEXEL,   R32G32_UINT)         /* per segment: id, strand            */ \
    /* Skin culling masks of the gather rays (ray_cull_layout.h; GLSL: lib/ray_cull.glsl): */     \
    X(RayCull,          5, TEXEL,   R32G32B32A32_UINT)   /* kRayCullTexels per strand          */ \
    X(EnvironmentMap,  12, TEXEL,   R32G32B32A32_SFLOAT) /* the lat-long map's texels          */ \
    X(Frame,           16, UNIFORM, UNDEFINED)           /* FrameUniforms                      */ \
    X(HairPoints,      17, TEXEL,   R32G32B32A32_SFLOAT) /* per point: P.xyz, radius           */ \
    X(HairFrames,      18, TEXEL,   R32G32B32A32_SFLOAT) /* per point: frame x.xyz, s          */ \
    X(HairTangents,    19, TEXEL,   R32G32B32A32_SFLOAT) /* per point: tangent.xyz, h_O        */ \
    X(PointStrand,     20, TEXEL,   R32_UINT)            /* per point: its strand              */ \
    X(Strands,         21, TEXEL,   R32G32B32A32_UINT)   /* per strand: first point, count, seed */ \
    X(StrandNormals,   22, TEXEL,   R32G32B32A32_SFLOAT) /* per strand: N_O.xyz, length        */ \
    X(StrandCache,     23, TEXEL,   R32G32B32A32_UINT)   /* per strand: StrandCacheTexel       */ \
    X(EntryOwner,      24, TEXEL,   R32_UINT)            /* per cache entry: its strand        */ \
    X(Samples,         25, STORAGE, UNDEFINED)           /* uint64 per sample: visibility record */ \
    X(SamplesTexel,    26, TEXEL,   R32G32_UINT)         /* the same buffer as texels          */ \
    X(Requests,        27, STORAGE, UNDEFINED)           /* uint per cache entry: 1 = requested */ \
    X(RequestsTexel,   48, TEXEL,   R32_UINT)            /* the same buffer (request reads)    */ \
    X(GatherList,      28, STORAGE, UNDEFINED)           /* GatherListHeader + entry indices   */ \
    X(CacheValues,     29, STORAGE, UNDEFINED)           /* vec4 per cache entry (gather)      */ \
    X(CacheTexel,      30, TEXEL,   R32G32B32A32_SFLOAT) /* the same buffer (resolve reads)    */ \
    X(Pixels,          31, STORAGE, UNDEFINED)           /* PixelOut per pixel                 */ \
    X(SkinNormals,     32, TEXEL,   R32G32B32A32_SFLOAT) /* 4 per skin triangle: vertex normals */ \
    X(Counters,        33, STORAGE, UNDEFINED)           /* RenderCounters                     */ \
    X(SkinTiles,       34, STORAGE, UNDEFINED)           /* float per tile: farthest skin depth */ \
    X(ReferenceValues, 35, STORAGE, UNDEFINED)           /* vec4 per sample and lobe           */ \
    X(ReferenceTexel,  36, TEXEL,   R32G32B32A32_SFLOAT) /* the same buffer (resolve reads)    */ \
    X(SkinValues,      37, STORAGE, UNDEFINED)           /* vec4 per sample: skin radiance     */ \
    X(SkinTexel,       38, TEXEL,   R32G32B32A32_SFLOAT) /* the same buffer (resolve reads)    */ \
    X(BigSegments,     39, STORAGE, UNDEFINED)           /* BigSegmentHeader + uvec2 per segment */ \
    /* (40, 41: bvh_test_layout.h.) The auto-density layer (render/occlusion_density.h): */   \
    X(StrandLayer,     42, TEXEL,   R32G32B32A32_SFLOAT) /* kLayerHeights entries per strand   */ \
    X(SkinLayer,       43, TEXEL,   R32G32B32A32_SFLOAT) /* 3 entries per skin triangle        */ \
    X(LayerCalibration,44, TEXEL,   R32G32_SFLOAT)       /* Omega per (height, mu) bin pair    */ \
    X(SkinList,        45, STORAGE, UNDEFINED)           /* GatherListHeader + skin sample indices */ \
    /* The grid layer (render/occlusion_grid.h): */                                              \
    X(LayerBricks,     46, TEXEL,   R32_UINT)            /* per brick: 0 empty, 1 + its place  */ \
    X(LayerVoxels,     47, TEXEL,   R32G32B32A32_UINT)   /* per voxel: M's six halves          */
// clang-format on

FG_BEGIN_NAMESPACE
#define FG_BINDING_CONSTANT(name, index, kind, format) FG_CONST uint kBinding##name = index;
FG_BINDINGS(FG_BINDING_CONSTANT)
#undef FG_BINDING_CONSTANT
FG_END_NAMESPACE

#ifdef __cplusplus
#include <vulkan/vulkan_core.h>

namespace fg::gpu {

struct BindingInfo {
    uint32_t index;
    VkDescriptorType type;
    VkFormat format; // of the texel view (TEXEL); VK_FORMAT_UNDEFINED otherwise
    const char* name;
};

inline constexpr VkDescriptorType kBindingKindTEXEL = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
inline constexpr VkDescriptorType kBindingKindSTORAGE = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
inline constexpr VkDescriptorType kBindingKindUNIFORM = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

inline constexpr BindingInfo kBindingInfos[] = {
#define FG_BINDING_INFO(name, index, kind, format) {index, kBindingKind##kind, VK_FORMAT_##format, #name},
    FG_BINDINGS(FG_BINDING_INFO)
#undef FG_BINDING_INFO
};

// The list's entry for `index`; nullptr for a number the list does not hold.
constexpr const BindingInfo* binding_info(uint32_t index) {
    for (const BindingInfo& b : kBindingInfos)
        if (b.index == index) return &b;
    return nullptr;
}

// The descriptor type and texel view format of binding `index` (the list's; a number not in it
// is a compile error where evaluated at compile time).
constexpr VkDescriptorType descriptor_type(uint32_t index) { return binding_info(index)->type; }
constexpr VkFormat texel_format(uint32_t index) { return binding_info(index)->format; }

// No number twice, and every texel binding with a format (checked at compile time).
constexpr bool bindings_well_formed() {
    for (const BindingInfo& a : kBindingInfos) {
        if ((a.type == kBindingKindTEXEL) != (a.format != VK_FORMAT_UNDEFINED)) return false;
        for (const BindingInfo& b : kBindingInfos)
            if (&a != &b && a.index == b.index) return false;
    }
    return true;
}
static_assert(bindings_well_formed(), "FG_BINDINGS: a number twice, or a texel binding without a "
                                      "format (or a format on a buffer)");

} // namespace fg::gpu
#endif

#endif
