#pragma once
// Helpers for the strand-preparation tests: grooms from point lists, a skin mesh with its BVH.
#include "bvh/triangle_bvh.h"
#include "prep/strand_prep.h"
#include "scene/procedural_groom.h"
#include "scene/groom.h"
#include "scene/mesh.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace fg::test {

// One strand per list, every point of radius 0.01.
inline scene::Groom groom_of(const std::vector<std::vector<glm::vec3>>& strands) {
    scene::Groom g;
    g.source = "test";
    g.strand_offsets.push_back(0);
    for (const auto& s : strands) {
        for (const glm::vec3& p : s) g.points.push_back(p), g.radii.push_back(0.01f);
        g.strand_offsets.push_back(static_cast<uint32_t>(g.points.size()));
    }
    return g;
}

// Curly fur of `count` strands 0.4 long, 10 points each, as the default scene grows (root
// tangents off the normal).
inline scene::GrowParams curly_fur(uint32_t count) {
    scene::GrowParams p;
    p.count = count;
    p.length = 0.4f;
    p.points = 10;
    p.curl_radius = 0.05f;
    p.curl_turns = 2;
    return p;
}

struct Skinned {
    scene::Mesh mesh;
    bvh::Bvh bvh;
    explicit Skinned(scene::Mesh m) : mesh(std::move(m)), bvh(bvh::build_triangle_bvh(mesh)) {}
    scene::HairInput input(const scene::Groom& g, uint64_t seed = 1) const { return {&g, &mesh, &bvh, seed}; }
    // Prepared with the default occlusion settings and no refinement (min_points 2: the output
    // points are the input's), fitted to the skin or not.
    scene::PreparedHair prepare(const scene::Groom& g, bool fit = true) const {
        scene::HairInput in = input(g);
        in.fit_to_skin = fit;
        scene::PrepOptions o;
        o.min_points = 2;
        return scene::prepare_hair(std::span(&in, 1), scene::Occlusion{}, o);
    }
};

} // namespace fg::test
