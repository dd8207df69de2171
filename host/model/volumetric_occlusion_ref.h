#pragma once
// Double-precision reference of shaders/lib/volumetric_occlusion.glsl (docs/model.md 1.5).
namespace fg::model {

// Transmittance of the fur layer for a ray leaving normalized height h (clamped to [0, 1]) with
// cosine mu to the occlusion normal; density is the layer's optical depth at normal incidence.
double volumetric_transmittance(double h, double mu, double density);

// The auto layer (shaders/lib/layer_density.glsl): `above` and `total` are the projected areas
// per unit skin area along the ray's line of the fur above the point and of the whole column;
// the ray crosses `above` upward (mu > 0), `total - above` downward; scale multiplies the depth.
double layer_transmittance(double above, double total, double mu, double scale);

} // namespace fg::model
