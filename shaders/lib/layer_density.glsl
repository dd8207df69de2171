// The volumetric layer with its density from the groom (density "auto", docs/model.md 1.5b). A
// segment of length l, diameter d and tangent t hides l d sqrt(1 - (w.t)^2) of the view along
// w. Summed over the fur above normalized height h per unit skin area, that is the column's
// projected area C(h, w), and the slab's optical depth along w is C / |mu| (mu = w.N_O):
//     T = exp(-scale * C / |mu|),  C = C(h, w) upward (mu > 0), C(0, w) - C(h, w) downward.
// C is taken as A sqrt(w^T S w), A the sum of l d per unit area and S the l d-weighted mean of
// I - t t^T (an SGGX-like second moment of the tangents): exact for parallel strands; for
// spread tangents it takes sqrt(mean sin^2) for mean sin (a few % more depth). The host bakes M per
// strand and per height (host/render/occlusion_density.h); a shading point fetches its column
// once (two entries interpolated in height, plus the whole column), a ray pays a quadratic form.
// C++ twin: host/model/volumetric_occlusion_ref.h.
#ifndef FG_LAYER_DENSITY_GLSL
#define FG_LAYER_DENSITY_GLSL
#include "render_layout.h"

// A per unit area and the symmetric S as diagonal (xx, yy, zz) and off-diagonal (xy, xz, yz).
struct LayerColumn {
    vec4 above_diag; vec3 above_off; // the fur above the point (A in w)
    vec4 total_diag; vec3 total_off; // the whole column, skin to tip
    uint cal_row;    // the calibration's height rows cal_row, cal_row + 1 ...
    float cal_frac;  // ... and the point's fraction between them
};

// The point's place between the calibration's height rows (layer_calibration.h).
void layer_calibration_row(inout LayerColumn c, float h) {
    float x = clamp(h * float(kCalibrationHeights) - 0.5, 0.0, float(kCalibrationHeights - 1u));
    c.cal_row = min(uint(x), kCalibrationHeights - 2u);
    c.cal_frac = x - float(c.cal_row);
}

// Omega at (the point's height, mu): two RG texels, linear in both.
float layer_calibration(samplerBuffer cal, LayerColumn c, float mu) {
    float y = clamp((mu + 1.0) * 0.5 * float(kCalibrationCosines) - 0.5, 0.0, float(kCalibrationCosines - 1u));
    uint j = min(uint(y), kCalibrationCosines - 2u);
    int base = int(c.cal_row * kCalibrationCosines + j);
    vec2 a = texelFetch(cal, base).xy, b = texelFetch(cal, base + 1).xy;
    return mix(mix(a.x, a.y, c.cal_frac), mix(b.x, b.y, c.cal_frac), y - float(j));
}

float layer_form(vec4 diag, vec3 off, vec3 w) {
    float q = dot(diag.xyz, w * w) + 2.0 * (off.x * w.x * w.y + off.y * w.x * w.z + off.z * w.y * w.z);
    return diag.w * sqrt(max(q, 0.0));
}

// Transmittance along unit w with mu = dot(w, N_O); scale multiplies the optical depth.
float layer_transmittance(LayerColumn c, vec3 w, float mu, float scale) {
    float above = layer_form(c.above_diag, c.above_off, w);
    float area = mu > 0.0 ? above : max(layer_form(c.total_diag, c.total_off, w) - above, 0.0);
    // As volumetric_transmittance: no fur stays T = 1 however small |mu|, grazing goes to 0.
    return exp(-(scale * area) / max(abs(mu), 1e-30));
}

// Entry `entry` of a layer table: (S diagonal, A), S off-diagonal (kLayerEntryTexels texels each).
void layer_entry(samplerBuffer table, uint entry, out vec4 diag, out vec3 off) {
    int base = int(entry * kLayerEntryTexels);
    diag = texelFetch(table, base);
    off = texelFetch(table, base + 1).xyz;
}

// The fur above normalized height h on a strand: its entries linear in height (the projected
// area above a height is continuous in it), clamped to [0, 1].
void layer_above(samplerBuffer table, uint strand, float h, out vec4 diag, out vec3 off) {
    uint first = strand * kLayerHeights;
    float x = clamp(h, 0.0, 1.0) * float(kLayerHeights - 1u);
    uint k = min(uint(x), kLayerHeights - 2u);
    float f = x - float(k);
    vec4 d0, d1;
    vec3 o0, o1;
    layer_entry(table, first + k, d0, o0);
    layer_entry(table, first + k + 1u, d1, o1);
    diag = mix(d0, d1, f);
    off = mix(o0, o1, f);
}

// The column of a strand at normalized height h.
LayerColumn layer_column_of_strand(samplerBuffer table, uint strand, float h) {
    LayerColumn c;
    layer_above(table, strand, h, c.above_diag, c.above_off);
    layer_entry(table, strand * kLayerHeights, c.total_diag, c.total_off);
    layer_calibration_row(c, h);
    return c;
}

// The hybrid (docs/renderer.md, "The hybrid"): the part of the path beyond the first `near`
// layer thicknesses, which the gather traces through the strands. The slab's path from h along
// w ends near / |mu| thicknesses in at height h + mu near; the layer from there on is the same
// column's fur above (mu > 0) or below (mu < 0) that height, so the strands between h and the
// near segment's end count in neither part twice. Past the layer's top or the skin: T = 1 (the
// skin's own test is exact). The column keeps the point's calibration row: Omega is calibrated
// for this far part from the shading point's height (render/layer_calibration.h).
// c: the point's column (layer_column_of_strand at h); two entries fetched per ray.
float layer_transmittance_beyond(samplerBuffer table, uint strand, LayerColumn c, float h, vec3 w,
                                 float mu, float near, float scale) {
    LayerColumn far = c;
    layer_above(table, strand, h + mu * near, far.above_diag, far.above_off);
    return layer_transmittance(far, w, mu, scale);
}

// The same for a point without a strand's table (the skin, whose column is its corners' whole
// columns, h = 0): the column's fur taken as uniform in height, the part beyond height mu near
// is that fraction of it (1 at near 0: the layer alone; 0 past the top: the ray-traced mode).
float layer_transmittance_beyond_column(LayerColumn c, vec3 w, float mu, float near, float scale) {
    LayerColumn far = c;
    far.above_diag.w *= clamp(1.0 - mu * near, 0.0, 1.0);
    return layer_transmittance(far, w, mu, scale);
}

#endif
