#pragma once
// The volumetric layer's density from the groom (density "auto", docs/model.md 1.5b): per strand
// and per height, and per skin triangle corner, the projected area of the fur above, as the
// quadratic form that shaders/lib/layer_density.glsl reads (render_layout.h, kLayerHeights).
//
// A strand's column is its neighbourhood's: the strands rooted within R of its root (itself
// left out: a gather ray skips its own strand), their segments' l d and l d (I - t t^T) summed
// over the part of each segment above each table height (in the neighbour's own normalized
// h_O, linear along the segment), weighted by a smooth kernel over the disc of radius R and
// divided by the kernel's area. R holds about
// kLayerNeighbours roots where the fur grows, so the layer follows dense and sparse regions
// and thins at a groom's edge; the height entries follow strands that thin, end and bend.
// A skin corner's column sums the strands rooted within R of the vertex. Derived from the
// prepared strands (children and refinement included), in the render's own arrays.
#include "render/render_input.h"

#include <glm/glm.hpp>

#include <vector>

namespace fg::scene {
struct Mesh;
}

namespace fg::render {

// Roots within R of a typical root. Each neighbour weighs 1 - (r/R)^2: about 72 roots' worth of
// independent samples, so a Poisson groom's column varies by about 12% from strand to strand.
inline constexpr double kLayerNeighbours = 96.0;

struct OcclusionDensity {
    std::vector<glm::vec4> strand_texels; // kLayerHeights * kLayerEntryTexels per strand
    std::vector<glm::vec4> skin_texels;   // 3 * kLayerEntryTexels per skin triangle
    double radius = 0;                    // R, scene units
    double median_depth = 0;              // median over strands of the whole column's A
    double seconds = 0;
};

// R, the neighbourhood radius the bake uses (about kLayerNeighbours roots within it of a
// typical root; 0 without strands).
double layer_neighbourhood_radius(const HairArrays& hair, const scene::Mesh* skin);

// skin may be null (no skin: no skin texels). threads: 0 for one per hardware thread; the
// result is the same to the bit on any number.
OcclusionDensity bake_occlusion_density(const HairArrays& hair, const scene::Mesh* skin, unsigned threads = 0);

} // namespace fg::render
