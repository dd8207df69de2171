#pragma once
// Per-strand data the renderer derives from the loaded grooms (docs/model.md 1.1, 1.5, 1.6):
// - control points, refined where sparse: a strand with fewer than PrepOptions::min_points
//   points has each segment split into ceil((min_points - 1) / (n - 1)) pieces on a centripetal
//   Catmull-Rom spline through its points (the originals are kept, so ends stay exact);
// - strands put on their skin unless the groom says otherwise (prep/skin_fit.h): a root off the
//   skin moves to its closest skin point with the whole strand, points under the skin are lifted
//   onto it (after refinement, so the added points are checked too);
// - a rotation-minimizing frame per point (fg::model::rotation_minimizing_frames), whose first
//   x is the skin's surface tangent at the root;
// - the occlusion normal N_O: the interpolated skin normal at the skin point closest to the root
//   (or the scene's override, or the root tangent when the groom has no skin);
// - h_O = dot(P - P_root, N_O) / layer thickness per point; the thickness is the scene's, or the
//   95th percentile over strands of the greatest height a strand reaches along N_O;
// - the strand's length and its sample seed (strand_seed(groom seed, strand index)).
// Its own layer (prep/, above scene and bvh: it needs the skin BVH's closest points and the
// model's frames); its types stay in namespace scene, being the scene's strands made ready.
#include "scene/groom.h"
#include "scene/mesh.h"
#include "scene/scene.h"
#include "scene/stable_random.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fg::bvh {
struct Bvh;
}

namespace fg::scene {

struct PrepOptions {
    uint32_t min_points = 8;     // refine strands with fewer control points than this
    double thickness_percentile = 0.95;
};

struct PrepStats {
    std::size_t strands = 0;
    std::size_t guide_strands = 0, child_strands = 0; // strands = their sum
    std::size_t points_in = 0, points_out = 0;
    std::size_t refined_strands = 0;
    std::size_t roots_on_skin = 0;      // N_O from a skin's closest point
    double mean_root_distance = 0;      // root to its skin as authored, scene units (over roots_on_skin)
    double max_root_distance = 0;
    std::size_t roots_moved = 0;        // strands translated onto their skin (prep/skin_fit.h)
    std::size_t points_lifted = 0;      // points under the skin lifted onto it
    std::size_t strands_cleared = 0;    // on their skin (moved or not), proved clear of it without
                                        // per-point queries (prep/skin_clearance.h)
    double seconds = 0;
};

struct PreparedHair {
    Groom hair;                            // refined points, radii, offsets; every groom in order
    std::vector<glm::vec3> tangents;       // per point: the frame's z (unit, root to tip)
    std::vector<glm::vec3> frame_x;        // per point: the frame's x (y = cross(t, x))
    std::vector<float> arc;                // per point: normalized arc length s in [0, 1]
    std::vector<float> heights;            // per point: h_O, normalized by layer_thickness
    std::vector<glm::vec3> occlusion_normals; // per strand: N_O (unit)
    std::vector<float> lengths;            // per strand, scene units
    std::vector<uint32_t> seeds;           // per strand
    std::vector<uint32_t> groom_of_strand; // per strand: index into the inputs
    float layer_thickness = 0;             // scene units
    bool thickness_derived = false;
    PrepStats stats;
};

struct HairInput {
    const Groom* groom = nullptr;
    const Mesh* skin = nullptr;       // null: no skin (N_O from the override or root tangent)
    const bvh::Bvh* skin_bvh = nullptr; // required with a skin
    uint64_t seed = 1;
    bool children = false;            // generated child strands (counted apart from the guides)
    bool fit_to_skin = true;          // with a skin: put the strands on it (prep/skin_fit.h)
};

// The sample seed of a groom's children: apart from its guides' (strand_seed(seed, index)).
inline uint64_t children_sample_seed(uint64_t groom_seed, uint64_t children_seed) {
    return hash3(groom_seed, children_seed, 0xc41dull);
}

// The points a strand of `n` control points has after refinement (the rule above).
inline std::size_t refined_point_count(std::size_t n, uint32_t min_points) {
    if (n >= min_points || n < 2) return n;
    return (n - 1) * ((min_points - 1 + n - 2) / (n - 1)) + 1;
}

PreparedHair prepare_hair(std::span<const HairInput> inputs, const Occlusion& occlusion,
                          const PrepOptions& options = {});

// The BVH of every mesh that a groom grows on, one per Scene::meshes entry (empty for the
// others): built once for the children (prep/child_strands.h) and the preparation both.
std::vector<bvh::Bvh> build_skin_bvhs(const Scene& scene);

// The scene's grooms on their skins; builds the skin BVHs it needs unless `skin_bvhs` (one per
// Scene::meshes entry, build_skin_bvhs') is given. Needs load_scene_assets() first.
PreparedHair prepare_hair(const Scene& scene, const PrepOptions& options = {},
                          const std::vector<bvh::Bvh>* skin_bvhs = nullptr);

} // namespace fg::scene
