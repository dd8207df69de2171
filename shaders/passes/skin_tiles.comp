#version 460
// Pass 1b: the farthest skin depth of each 8x8 pixel tile (+inf where any sample sees no skin).
// The hair raster skips a segment lying behind the skin in every tile it touches: on a furball
// that is the whole back half of the fur.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "render_common.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(set = 0, binding = kBindingSamplesTexel) uniform usamplerBuffer sample_records;
layout(scalar, set = 0, binding = kBindingSkinTiles) writeonly buffer Tiles { float tiles[]; };
layout(push_constant, scalar) uniform Push { PassPush push; };

void main() {
    uint tile = pass_item(1u);
    if (tile >= push.item_count) return;
    uint tiles_x = (frame.resolution.x + kSkinTileSize - 1u) / kSkinTileSize;
    uvec2 origin = uvec2(tile % tiles_x, tile / tiles_x) * kSkinTileSize;
    uvec2 end = min(origin + uvec2(kSkinTileSize), frame.resolution);
    float farthest = 0.0;
    for (uint y = origin.y; y < end.y; ++y)
        for (uint x = origin.x; x < end.x; ++x)
            for (uint k = 0u; k < frame.spp; ++k) {
                uvec2 r = texelFetch(sample_records, int(sample_index(uvec2(x, y), k))).xy;
                // An empty sample: nothing bounds hair there.
                farthest = max(farthest, record_primitive(r) == kPrimitiveNone
                                             ? uintBitsToFloat(0x7f800000u) : record_depth(r));
            }
    tiles[tile] = farthest;
}
