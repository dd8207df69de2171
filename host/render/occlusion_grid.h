#pragma once
// The auto layer as a grid in space (occlusion.layer "grid", docs/model.md 1.5c): the fur's
// projected-area tensor per voxel, and a gather ray's optical depth marched through it. Where
// the column layer (occlusion_density.h) takes the fur above a point as an unbounded slab of its
// root's neighbourhood, the grid follows the fur where it really is: a thin crest a ray leaves
// through its side, long hair that flows away from its roots, the far side of a head.
//
// Per voxel of side v, over the segments' length l, diameter d and tangent t inside it
// (trilinear splats of points at most v / 4 apart): L = sum l d and S = sum l d (I - t t^T).
// The extinction along unit w is sigma(w) = sqrt(L w^T S w) / v^3 (as the column's A sqrt(w^T
// S w / L)), so a voxel stores the symmetric M = L S / v^4 and sqrt(w^T M w) is the optical depth
// of one voxel's length: scale-free, six halves in one RGBA32UI texel. Voxels are kept in bricks
// of kLayerBrickSide^3; empty bricks cost nothing (index 0). The march: kLayerGridSteps steps from
// the ray's start, one voxel and then growing by kLayerGridGrowth, each sampled at its centre
// (nearest voxel), until the grid's box ends (lib/layer_grid.glsl; the C++ twin below).
#include "render/render_input.h"
#include "render_layout.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace fg::scene {
struct Mesh;
}

namespace fg::render {

struct OcclusionGrid {
    glm::vec3 origin{0.0f};    // the box's low corner (the hair's coordinates)
    float voxel = 0.0f;        // v, scene units
    glm::uvec3 voxels{0u};     // the box in voxels (a multiple of kLayerBrickSide per axis)
    std::vector<uint32_t> brick_index; // per brick (x fastest): 0 empty, else 1 + its place in texels
    std::vector<glm::uvec4> texels;    // kLayerBrickSide^3 per kept brick: packHalf2x16 (Mxx, Myy),
                                       // (Mzz, Mxy), (Mxz, Myz), 0
    // The fur's ball, in voxel units: xyz centre, w radius (rounded up). Every voxel holding fur
    // lies inside it whole, so no march sample past it adds depth (lib/layer_grid.glsl). An
    // infinite radius (a grid made by hand, or without fur): no ball, the march ends at the box.
    glm::vec4 ball{0.0f, 0.0f, 0.0f, std::numeric_limits<float>::infinity()};
    double seconds = 0.0;
    bool empty() const { return texels.empty(); }
};

// v = R / 4 (R: the column bake's neighbourhood radius) within [H / 24, H / 8] (H: the layer's
// thickness), grown until the kept bricks fit kLayerMaxBricks. No strands: an empty grid.
// threads: 0 for one per hardware thread; the grid is the same to the bit on any number.
// max_bricks: the cap (tests try a smaller one).
OcclusionGrid bake_occlusion_grid(const HairArrays& hair, const scene::Mesh* skin, float layer_thickness,
                                  unsigned threads = 0, std::size_t max_bricks = gpu::kLayerMaxBricks);

// Where a ray from q (voxel units) along unit w leaves the grid's fur ball, padded for rounding;
// negative if it never meets it. The GLSL's twin (layer_grid_ball_exit), in float.
float fur_ball_exit(const glm::vec3& q, const glm::vec3& w, const glm::vec4& ball);

// The optical depth sum sqrt(w^T M w) over the march from `start` (scene units along unit w),
// in voxel lengths; stops early once it passes `stop`. The GLSL's twin, in float.
float grid_depth(const OcclusionGrid& grid, const glm::vec3& origin, const glm::vec3& w, float start,
                 float stop = 1e30f);

} // namespace fg::render
