#version 460
// Pass 2: hair visibility. Each invocation rasterizes one hair segment: it walks the pixels its
// projected capsule can touch along the major axis, tests every sample exactly, and keeps the
// nearest hit per sample with a 64-bit atomicMin of (depth, point index). Order-independent,
// so the result is the same on any thread count.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "render_common.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(scalar, set = 0, binding = kBindingSamples) buffer Samples { uint64_t samples[]; };
layout(scalar, set = 0, binding = kBindingSkinTiles) readonly buffer Tiles { float skin_tiles[]; };
layout(scalar, set = 0, binding = kBindingCounters) buffer Counters { RenderCounters counters; };
layout(push_constant, scalar) uniform Push { PassPush push; };

// Upper bound on the pixels one segment may visit: a strand right at the lens cannot stall the
// frame (it is drawn incompletely instead).
const uint kMaxPixelsPerSegment = 1u << 18;

void main() {
    uint i = pass_item(push.pass_arg0);
    if (i + 1u >= frame.point_count) return;
    if (texelFetch(point_strand, int(i)).x != texelFetch(point_strand, int(i + 1u)).x) return;
    ScreenSegment seg;
    if (!screen_segment(i, seg)) return;

    float r_max = max(seg.ra * pixels_per_unit(seg.pa.z), seg.rb * pixels_per_unit(seg.pb.z));
    if (HAS_SKIN) {
        // Behind the skin in every tile the segment's screen bounds touch: nothing to draw.
        vec2 lo = max(min(seg.pa.xy, seg.pb.xy) - r_max, vec2(0.0));
        vec2 hi = min(max(seg.pa.xy, seg.pb.xy) + r_max, vec2(frame.resolution) - 1.0);
        if (any(greaterThan(lo, hi))) return; // off screen
        uvec2 t0 = uvec2(lo) / kSkinTileSize, t1 = uvec2(hi) / kSkinTileSize;
        if ((t1.x - t0.x + 1u) * (t1.y - t0.y + 1u) <= 16u) {
            float nearest = min(seg.pa.z, seg.pb.z) - max(seg.ra, seg.rb);
            uint tiles_x = (frame.resolution.x + kSkinTileSize - 1u) / kSkinTileSize;
            bool hidden = true;
            for (uint ty = t0.y; ty <= t1.y && hidden; ++ty)
                for (uint tx = t0.x; tx <= t1.x && hidden; ++tx)
                    hidden = skin_tiles[ty * tiles_x + tx] < nearest;
            if (hidden) return;
        }
    }
    vec2 d = seg.pb.xy - seg.pa.xy;
    bool x_major = abs(d.x) >= abs(d.y);
    vec2 a = x_major ? seg.pa.xy : seg.pa.yx; // (major, minor)
    vec2 dd = x_major ? d : d.yx;
    ivec2 res = x_major ? ivec2(frame.resolution) : ivec2(frame.resolution.yx);
    float slope = dd.x != 0.0 ? dd.y / dd.x : 0.0;
    // Half-width of the capsule along the minor axis at a column centre, plus the minor-axis
    // drift across half a column: every pixel the capsule overlaps in the column is inside.
    float half_minor = r_max * sqrt(1.0 + slope * slope) + 0.5 * abs(slope);
    int m0 = max(int(floor(min(a.x, a.x + dd.x) - r_max)), 0);
    int m1 = min(int(floor(max(a.x, a.x + dd.x) + r_max)), res.x - 1);
    // Cheap rejects before the exact test: the pixel centre, then each sample, against the
    // widest radius; only the survivors pay for segment_sample (which the resolve repeats).
    float inv_len2 = dot(d, d) > 0.0 ? 1.0 / dot(d, d) : 0.0;
    float reach = r_max + 0.70711; // half a pixel diagonal
    uint visited = 0u;
    for (int m = m0; m <= m1 && visited < kMaxPixelsPerSegment; ++m) {
        float t = dd.x != 0.0 ? clamp((float(m) + 0.5 - a.x) / dd.x, 0.0, 1.0) : 0.0;
        float c = a.y + t * dd.y;
        int n0 = max(int(floor(c - half_minor)), 0);
        int n1 = min(int(floor(c + half_minor)), res.y - 1);
        for (int n = n0; n <= n1; ++n) {
            ++visited;
            uvec2 pixel = x_major ? uvec2(m, n) : uvec2(n, m);
            vec2 centre = vec2(pixel) + 0.5;
            vec2 off = centre - (seg.pa.xy + clamp(dot(centre - seg.pa.xy, d) * inv_len2, 0.0, 1.0) * d);
            if (dot(off, off) > reach * reach) continue;
            for (uint k = 0u; k < frame.spp; ++k) {
                vec2 sp = sample_position(pixel, k);
                vec2 o = sp - (seg.pa.xy + clamp(dot(sp - seg.pa.xy, d) * inv_len2, 0.0, 1.0) * d);
                if (dot(o, o) > r_max * r_max) continue;
                vec4 hit = segment_sample(seg, sp);
                if (hit.y > hit.z * hit.z) continue;
                atomicMin(samples[sample_index(pixel, k)], make_record(hit.w, i));
            }
        }
    }
    // A segment over thousands of pixels at high spp can spend lavapipe's loop budget
    // (render_layout.h): then it was drawn incompletely, and the frame is refused.
    FG_COUNT(counters.truncated_invocations, fg_loop_budget_left() ? 0u : 1u);
}
