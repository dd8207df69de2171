#pragma once
// Where the fur layer lies over the skin. docs/model.md 1.5 models the fur as a homogeneous layer
// over the skin and leaves open where that layer ends; our reading is that it lies only where
// strands grow. Skin with no strand rooted near it (the bear's bald muzzle, the mohawk's body)
// is then not dimmed by fur it does not have.
//
// Per skin vertex, the fraction of the layer's density present above it, in [0, 1], from the
// strand roots around it:
//     count(v)    = roots within R of v (straight-line distance)
//     coverage(v) = min(1, count(v) / (typical / 2)),  typical = median count over the vertices
//                   that have any root within R,
// with R sized to the roots' spacing where they grow (about kTypicalRoots in the disc), not to
// the strands' length: a long-haired mohawk covers its strip, not the body its hair reaches
// over. So coverage is 1 under the fur, 0 farther than R from it, and fades over about R at
// its edge. The coverage lives on the vertices: a triangle much larger than R blurs the edge.
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace fg::render {

struct FurCoverage {
    std::vector<float> vertex; // per skin vertex, in [0, 1]
    double radius = 0.0;       // R, scene units
    double typical = 0.0;      // median root count within R (vertices with any)
};

// 32 roots in a disc: a vertex under the fur counts under half of that (coverage below 1) with
// probability 1e-3, under a quarter (below 0.5) with 1e-7, for Poisson-placed roots.
inline constexpr double kTypicalRoots = 32.0;

// roots: one per strand; non-finite ones are ignored.
FurCoverage fur_coverage(const scene::Mesh& skin, std::span<const glm::vec3> roots);

} // namespace fg::render
