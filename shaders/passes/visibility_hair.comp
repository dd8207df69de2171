#version 460
// Pass 2: hair visibility. Each invocation rasterizes one hair segment: it walks the pixels its
// projected capsule can touch along the major axis, tests every sample exactly, and keeps the
// nearest hit per sample with a 64-bit atomicMin of (depth, point index). Order-independent,
// so the result is the same on any thread count and for any split into pieces. A segment with
// more pixel samples than a piece holds is listed instead, and a second dispatch of this pass
// (push.pass_arg1 = 1) draws it one piece per invocation: a strand at the lens at high spp
// neither spends lavapipe's loop budget nor serializes a GPU.
#extension GL_EXT_scalar_block_layout : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "render_common.glsl"

layout(local_size_x = kRenderGroupSize) in;
layout(scalar, set = 0, binding = kBindingSamples) buffer Samples { uint64_t samples[]; };
// The same records as texels (low, high word: visibility_record.glsl, record_depth): a sample
// whose kept depth word is already below a hit's needs no atomic. A word read cannot tear, and
// a stale one is only larger (records only fall), so the test never drops a nearer hit. A
// texel fetch, not a storage buffer read: lavapipe reads a storage buffer one lane at a time.
layout(set = 0, binding = kBindingSamplesTexel) uniform usamplerBuffer sample_records;
layout(scalar, set = 0, binding = kBindingSkinTiles) readonly buffer Tiles { float skin_tiles[]; };
layout(scalar, set = 0, binding = kBindingCounters) buffer Counters { RenderCounters counters; };
// Segments too large for one invocation (render_layout.h, BigSegmentHeader).
layout(scalar, set = 0, binding = kBindingBigSegments) buffer BigSegments {
    BigSegmentHeader big_header;
    uvec2 big[];
};
layout(push_constant, scalar) uniform Push { PassPush push; };

// The pixels a segment's capsule can touch, walked column by column along its major axis, cut
// into pieces of at most frame.visibility_piece_samples pixel samples: blocks of
// cols_per_piece columns by rows_per_piece rows of each column's span.
struct SegmentRaster {
    ScreenSegment seg;
    bool x_major;
    vec2 a, dd;  // seg.pa and pb - pa as (major, minor) coordinates
    int res_minor;
    float slope, half_minor, r_max;
    int m0, m1;  // column range, clipped to the screen
    uint cols_per_piece, rows_per_piece, row_blocks, pieces;
};

// False when segment i draws nothing: not a segment, off screen or behind the skin.
bool segment_raster(uint i, out SegmentRaster r) {
    r.pieces = 0u;
    if (i + 1u >= frame.point_count) return false;
    if (texelFetch(point_strand, int(i)).x != texelFetch(point_strand, int(i + 1u)).x) return false;
    if (!screen_segment(i, r.seg)) return false;
    ScreenSegment seg = r.seg;
    r.r_max = max(seg.ra * pixels_per_unit(seg.pa.z), seg.rb * pixels_per_unit(seg.pb.z));
    if (HAS_SKIN) {
        // Behind the skin in every tile the segment's screen bounds touch: nothing to draw.
        vec2 lo = max(min(seg.pa.xy, seg.pb.xy) - r.r_max, vec2(0.0));
        vec2 hi = min(max(seg.pa.xy, seg.pb.xy) + r.r_max, vec2(frame.resolution) - 1.0);
        if (any(greaterThan(lo, hi))) return false; // off screen
        uvec2 t0 = uvec2(lo) / kSkinTileSize, t1 = uvec2(hi) / kSkinTileSize;
        if ((t1.x - t0.x + 1u) * (t1.y - t0.y + 1u) <= 16u) {
            float nearest = min(seg.pa.z, seg.pb.z) - max(seg.ra, seg.rb);
            uint tiles_x = (frame.resolution.x + kSkinTileSize - 1u) / kSkinTileSize;
            bool hidden = true;
            for (uint ty = t0.y; ty <= t1.y && hidden; ++ty)
                for (uint tx = t0.x; tx <= t1.x && hidden; ++tx)
                    hidden = skin_tiles[ty * tiles_x + tx] < nearest;
            if (hidden) return false;
        }
    }
    vec2 d = seg.pb.xy - seg.pa.xy;
    r.x_major = abs(d.x) >= abs(d.y);
    r.a = r.x_major ? seg.pa.xy : seg.pa.yx;
    r.dd = r.x_major ? d : d.yx;
    int res_major = int(r.x_major ? frame.resolution.x : frame.resolution.y);
    r.res_minor = int(r.x_major ? frame.resolution.y : frame.resolution.x);
    r.slope = r.dd.x != 0.0 ? r.dd.y / r.dd.x : 0.0;
    // Half-width of the capsule along the minor axis at a column centre, plus the minor-axis
    // drift across half a column: every pixel the capsule overlaps in the column is inside.
    r.half_minor = r.r_max * sqrt(1.0 + r.slope * r.slope) + 0.5 * abs(r.slope);
    // Clamped as floats: a segment at the near plane can reach far past the screen, where an
    // int conversion would be undefined.
    r.m0 = int(clamp(floor(min(r.a.x, r.a.x + r.dd.x) - r.r_max), 0.0, float(res_major)));
    r.m1 = int(clamp(floor(max(r.a.x, r.a.x + r.dd.x) + r.r_max), -1.0, float(res_major - 1)));
    if (r.m1 < r.m0) return false;
    // A column spans at most 2 half_minor + 2 rows (and the screen's); a piece takes whole
    // samples of at most rows_per_piece rows of cols_per_piece columns.
    uint cols = uint(r.m1 - r.m0 + 1);
    // (One row of slack: c +- half_minor round at the precision of c, this bound at that of
    // half_minor.)
    uint rows = uint(min(2.0 * r.half_minor + 3.0, float(r.res_minor)));
    r.cols_per_piece = cols;
    r.rows_per_piece = rows;
    r.row_blocks = 1u;
    r.pieces = 1u;
    // The product in float (it can pass 2^32); the divisions only for the few large segments
    // (integer division is scalar on lavapipe).
    uint budget = max(frame.visibility_piece_samples, 1u);
    if (float(cols) * float(rows) * float(frame.spp) > float(budget)) {
        r.rows_per_piece = clamp(budget / frame.spp, 1u, rows);
        r.cols_per_piece = clamp(budget / (r.rows_per_piece * frame.spp), 1u, cols);
        r.row_blocks = (rows + r.rows_per_piece - 1u) / r.rows_per_piece;
        r.pieces = ((cols + r.cols_per_piece - 1u) / r.cols_per_piece) * r.row_blocks;
    }
    return true;
}

// Tests every sample of the piece's pixels exactly and keeps the nearest hit per sample.
void draw_piece(uint i, SegmentRaster r, uint piece) {
    ScreenSegment seg = r.seg;
    vec2 d = seg.pb.xy - seg.pa.xy;
    uint col_block = 0u, row_block = 0u;
    if (r.pieces > 1u) { // integer division is scalar on lavapipe: only for pieces
        col_block = piece / r.row_blocks;
        row_block = piece % r.row_blocks;
    }
    int m_first = r.m0 + int(col_block * r.cols_per_piece);
    int m_last = min(r.m1, m_first + int(r.cols_per_piece) - 1);
    // Cheap rejects before the exact test: the pixel centre, then each sample, against the
    // widest radius; only the survivors pay for segment_sample (which the resolve repeats).
    float inv_len2 = dot(d, d) > 0.0 ? 1.0 / dot(d, d) : 0.0;
    float reach = r.r_max + 0.70711; // half a pixel diagonal
    uint side = sample_grid_side();
    // One loop over the piece's samples, not one per column, row and sample: lavapipe runs a
    // subgroup's loop for as long as its busiest lane and executes every branch under a mask,
    // so nested loops pay each level's longest lane (a column's tallest span, then spp for a
    // pixel whose centre missed). One iteration per tested sample, per pixel whose centre
    // misses and per empty column.
    int m = m_first, n = 1, n1 = 0; // n > n1: column m's span not yet set up
    uint k = 0u, cx = 0u, cy = 0u;  // sample k of the pixel and its cell, (k % side, k / side)
    while (m <= m_last) {
        if (n > n1) {
            float t = r.dd.x != 0.0 ? clamp((float(m) + 0.5 - r.a.x) / r.dd.x, 0.0, 1.0) : 0.0;
            float c = r.a.y + t * r.dd.y;
            n = int(clamp(floor(c - r.half_minor), 0.0, float(r.res_minor))) +
                int(row_block * r.rows_per_piece);
            n1 = min(int(clamp(floor(c + r.half_minor), -1.0, float(r.res_minor - 1))),
                     n + int(r.rows_per_piece) - 1);
        }
        bool live = n <= n1;
        uvec2 pixel = r.x_major ? uvec2(m, n) : uvec2(n, m);
        if (live && k == 0u) {
            vec2 centre = vec2(pixel) + 0.5;
            vec2 off = centre - (seg.pa.xy + clamp(dot(centre - seg.pa.xy, d) * inv_len2, 0.0, 1.0) * d);
            if (dot(off, off) > reach * reach) {
                live = false;
                ++n;
            }
        }
        if (live) {
            vec2 sp = sample_position_in_cell(pixel, k, uvec2(cx, cy), side);
            vec2 o = sp - (seg.pa.xy + clamp(dot(sp - seg.pa.xy, d) * inv_len2, 0.0, 1.0) * d);
            if (dot(o, o) <= r.r_max * r.r_max) {
                vec4 hit = segment_sample(seg, sp);
                uint index = sample_index(pixel, k);
                bool nearer = texelFetch(sample_records, int(index)).y >= floatBitsToUint(hit.w);
                if (hit.y <= hit.z * hit.z && nearer)
                    atomicMin(samples[index], make_record(hit.w, i));
            }
            if (++cx == side) {
                cx = 0u;
                ++cy;
            }
            if (++k == frame.spp) {
                k = cx = cy = 0u;
                ++n;
            }
        }
        if (n > n1) ++m;
    }
}

void main() {
    uint item = pass_item(push.pass_arg0);
    bool pieces = push.pass_arg1 != 0u; // the second dispatch: one piece of a listed segment each
    uint i = item, piece = 0u;
    if (pieces) {
        if (item >= push.item_count) return;
        // The listed segment whose pieces hold this one: the last with first piece <= item.
        uint lo = 0u, hi = big_header.count;
        while (hi - lo > 1u) {
            uint mid = (lo + hi) / 2u;
            if (big[mid].y <= item) lo = mid;
            else hi = mid;
        }
        i = big[lo].x;
        piece = item - big[lo].y;
    }
    SegmentRaster r;
    if (!segment_raster(i, r) || piece >= r.pieces) return;
    if (!pieces && r.pieces > 1u) {
        // Too much for one invocation: listed, drawn by the second dispatch.
        big[atomicAdd(big_header.count, 1u)] = uvec2(i, r.pieces);
        return;
    }
    draw_piece(i, r, piece);
    // A piece stays well inside lavapipe's loop budget (render_layout.h); should a piece ever
    // spend it, the segment was drawn incompletely, and the frame is refused.
    FG_COUNT(counters.truncated_invocations, fg_loop_budget_left() ? 0u : 1u);
}
