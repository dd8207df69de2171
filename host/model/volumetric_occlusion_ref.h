#pragma once
// Double-precision reference of shaders/lib/volumetric_occlusion.glsl (docs/model.md 1.5).
namespace fg::model {

// Transmittance of the fur layer for a ray leaving normalized height h (clamped to [0, 1]) with
// cosine mu to the occlusion normal; density is the layer's optical depth at normal incidence.
double volumetric_transmittance(double h, double mu, double density);

} // namespace fg::model
