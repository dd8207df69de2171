#pragma once
// The auto layer calibrated against the strands themselves, once at load (docs/model.md 1.5b, "what
// is left after the mean"). The mean-field depth of occlusion_density.h is right for strands
// placed independently; real grooms are clumped (children around their guides, locks), and
// clumped strands shadow less than their projected area says: attenuation slower than
// exponential. So the groom is traced once: rays in uniformly random directions from random
// points on the strands (each skipping its own strand, as a gather ray does; rays the skin
// blocks are left out, the gathers test the skin exactly) against the host hair BVH, and per
// (height, direction) bin a factor Omega on the layer's optical depth is solved for, so that
// the layer's mean transmittance over the bin's rays, mean exp(-Omega tau), equals the traced
// mean visibility: a clumping index, as in forest canopies' gap fraction exp(-G Omega LAI / mu).
// Bins: kCalibrationHeights in normalized height by kCalibrationCosines in mu = w.N_O over
// [-1, 1]; a gather ray interpolates Omega in both (two texel fetches, lib/layer_density.glsl).
#include "render/occlusion_density.h"
#include "render/occlusion_grid.h"
#include "render/render_input.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <variant>
#include <vector>

namespace fg::bvh {
struct Bvh;
}
namespace fg::scene {
struct Mesh;
}

namespace fg::render {

// The layer a calibration is for: the column layer's tables (occlusion_density.h) or the grid
// (occlusion_grid.h), whose marched depth it takes instead of the column's.
using CalibratedLayer =
    std::variant<std::reference_wrapper<const OcclusionDensity>, std::reference_wrapper<const OcclusionGrid>>;

// The host hair BVH the calibration traces where the renderer needs no other (no ray-traced
// hair on the device): built over runs of this many segments (bvh/segment_bvh.h), the same
// hits. The bear with children (2.5 M segments): its build 1.7-1.8 s -> 1.0-1.4 s, the auto
// layer median 2.02 -> 1.62 s; Figure 1's auto layer unchanged (the bake is its longer branch);
// runs of 4 slow Figure 1's calibration more (docs/benchmarks.md, "The calibration's hair tree").
inline constexpr uint32_t kCalibrationSegmentsPerBox = 3;

struct CalibrationOptions {
    uint32_t points = 12288;  // random points on the strands
    uint32_t directions = 8;  // uniform random directions from each
    uint64_t seed = 1;
    // The hybrid (lib/layer_density.glsl, layer_transmittance_beyond): rays blocked within
    // near_distance (scene units; near_height layer thicknesses) count as blocked in the layer's
    // mean too, the others carry the layer's depth beyond the near range, so Omega is solved
    // for the part of the path the layer stands for. 0: the whole path.
    float near_height = 0;
    float near_distance = 0;
    unsigned threads = 0;     // 0: one per hardware thread (the same bits on any number)
};

struct LayerCalibration {
    // Omega per bin, row-major by height: omega[k * kCalibrationCosines + j].
    std::vector<float> omega;
    std::vector<uint32_t> rays; // per bin: the rays that decided it (0: filled from neighbours)
    // Per decided bin: the traced mean visibility of its rays, and the layer's mean
    // exp(-Omega tau) over the same rays at the solved Omega (equal unless Omega hit a bound).
    std::vector<float> traced_visible, layer_visible;
    // The texels the GPU reads (render_layout.h, kBindingLayerCalibration).
    std::vector<glm::vec2> texels() const;
    uint64_t traced = 0;
    double seconds = 0;
    double points_seconds = 0; // of which choosing the points (serial)
};

// `groom` and `hair_bvh` are the hair as groom_of(hair) gives it and its segment BVH (the
// GpuScene's, shared with the ray-traced mode). skin and skin_bvh may be null (no skin: no ray
// is left out). Without strands: Omega = 1.
LayerCalibration calibrate_layer(const HairArrays& hair, const scene::Groom& groom,
                                 const bvh::Bvh& hair_bvh, CalibratedLayer layer,
                                 const scene::Mesh* skin, const bvh::Bvh* skin_bvh,
                                 const CalibrationOptions& options = {});

// The mean-field layer's projected area crossed by a ray along unit w (mu = w.N_O) from
// normalized height h on `strand`, as the GLSL computes it (lib/layer_density.glsl).
double layer_area_crossed(const OcclusionDensity& density, uint32_t strand, double h,
                          const glm::dvec3& w, double mu);

} // namespace fg::render
