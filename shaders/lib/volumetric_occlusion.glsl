// Volumetric hair occlusion (docs/model.md 1.5, after Neulander 2004 with the 2007 projection
// refinement): the fur is a homogeneous layer over the skin, from normalized height 0 (skin) to
// 1 (the layer's top). A ray leaving normalized height h along a direction whose cosine with
// the occlusion normal N_O is mu crosses the layer above it (mu > 0: a path of (1 - h) / mu
// thicknesses) or below it (mu < 0: h / -mu, toward the skin), and Beer-Lambert gives
//     T = exp(-density * path),
// density being the optical depth of the whole layer at normal incidence: scale-free and
// art-directable. Over a flat skin this is exactly the analytic slab. Noise-free and cheap;
// its blind spot, nonlocal shadowing, is what the exact skin BVH test adds back.
// C++ twin: host/model/volumetric_occlusion_ref.h.
#ifndef FG_VOLUMETRIC_OCCLUSION_GLSL
#define FG_VOLUMETRIC_OCCLUSION_GLSL

float volumetric_transmittance(float h, float mu, float density) {
    float hc = clamp(h, 0.0, 1.0);
    float thickness = mu > 0.0 ? 1.0 - hc : hc;
    // density * thickness first: 0 stays 0 (T = 1) however small |mu| is; a grazing ray with
    // layer to cross goes to exp(-inf) = 0, never NaN.
    return exp(-(density * thickness) / max(abs(mu), 1e-30));
}

#endif
