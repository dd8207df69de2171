// The auto layer as a grid in space (occlusion.layer "grid"; host/render/occlusion_grid.h): a
// gather ray's optical depth, marched through the voxels' projected-area tensors M (one voxel's
// optical depth along w is sqrt(w^T M w)). kLayerGridSteps steps from `start`, the first one
// voxel long and each kLayerGridGrowth times the last (fine near the point, where the fur's
// structure matters most; 12 steps of 1.2x reach about 40 voxels), each sampled at its centre (nearest
// voxel), until the box or the fur's ball ends or the depth passes `stop`: two texel fetches a step (its brick,
// its voxel), one in an empty brick. Deterministic: no jitter, so a
// point's gathers are the same every frame. C++ twin: grid_depth (occlusion_grid.h).
#ifndef FG_LAYER_GRID_GLSL
#define FG_LAYER_GRID_GLSL
#include "render_layout.h"
#include "lib/ray.glsl"

// Where a ray along unit w from q0 leaves the fur's ball (OcclusionGrid::ball, voxel units;
// negative: it never meets it). Past it no sample lands in a voxel with fur, so the march ends
// with the depth the full march would find. The radius grows by m = kLayerBallPad +
// kLayerBallPadPerVoxel (2 |d|_max + r) for rounding: the chord's computed half-length then exceeds the unpadded ball's by more than
// m / 2, more than the errors of the line's offset, its foot and the samples' places (each a
// few ulps of the distances involved, under 1e-6 of them). C++ twin: fur_ball_exit.
float layer_grid_ball_exit(vec3 q0, vec3 w, vec4 ball) {
    vec3 d = q0 - ball.xyz;
    vec3 ad = abs(d);
    float r = ball.w + kLayerBallPad + kLayerBallPadPerVoxel * (2.0 * max(ad.x, max(ad.y, ad.z)) + ball.w);
    float foot;
    vec3 off = line_offset(d, w, foot);
    float h2 = r * r - dot(off, off);
    return h2 < 0.0 ? -1.0 : foot + sqrt(h2);
}

// origin and the box in voxel units: q0 = (p - grid_origin) / voxel, size = the box in voxels,
// ball: the fur's (OcclusionGrid::ball).
float layer_grid_depth(usamplerBuffer bricks, usamplerBuffer voxels, vec3 q0, vec3 w, uvec3 size, vec4 ball,
                       float start, float stop) {
    vec3 s = vec3(size);
    // The box's slab interval (a zero component: inside for all t, or never).
    float enter = 0.0, exit = 3.0e38;
    for (int a = 0; a < 3; ++a) {
        if (w[a] == 0.0) {
            if (q0[a] < 0.0 || q0[a] >= s[a]) exit = -1.0;
            continue;
        }
        float t0 = (0.0 - q0[a]) / w[a], t1 = (s[a] - q0[a]) / w[a];
        enter = max(enter, min(t0, t1));
        exit = min(exit, max(t0, t1));
    }
    exit = min(exit, layer_grid_ball_exit(q0, w, ball));
    uvec3 nb = size / kLayerBrickSide;
    float tau = 0.0;
    float a = max(start, enter), step = 1.0;
    for (uint i = 0u; i < kLayerGridSteps && tau <= stop; ++i) {
        float t = a + 0.5 * step;
        if (t >= exit) break;
        uvec3 c = uvec3(clamp(ivec3(floor(q0 + w * t)), ivec3(0), ivec3(size) - 1));
        uvec3 b = c / kLayerBrickSide, l = c % kLayerBrickSide;
        uint brick = texelFetch(bricks, int((b.z * nb.y + b.y) * nb.x + b.x)).x;
        if (brick != 0u) {
            uvec4 v = texelFetch(voxels, int((brick - 1u) * (kLayerBrickSide * kLayerBrickSide * kLayerBrickSide) +
                                             (l.z * kLayerBrickSide + l.y) * kLayerBrickSide + l.x));
            vec2 xy = unpackHalf2x16(v.x), zo = unpackHalf2x16(v.y), oo = unpackHalf2x16(v.z);
            float m = xy.x * w.x * w.x + xy.y * w.y * w.y + zo.x * w.z * w.z +
                      2.0 * (zo.y * w.x * w.y + oo.x * w.x * w.z + oo.y * w.y * w.z);
            tau += step * sqrt(max(m, 0.0));
        }
        a += step;
        step *= kLayerGridGrowth;
    }
    return tau;
}

#endif
