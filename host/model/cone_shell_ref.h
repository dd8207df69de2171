#pragma once
// Double-precision reference of the cone-shell lobes (docs/model.md 1.2, 1.3), written from the
// design's formulas; shaders/lib/cone_shell.glsl is the float version the passes run and the
// tests hold the two together. Canonical hair frame: z = unit tangent T. Conventions (clamping,
// thin shells as deltas, the two estimators) are those documented in cone_shell.glsl.
#include "lobe_layout.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace fg::model {

enum class Lobe : uint32_t { Diffuse = gpu::kLobeDiffuse, Specular = gpu::kLobeSpecular };

struct ConeShell {
    double th_min = 0.0, th_max = 0.0; // clamped: 0 <= th_min <= th_max <= pi
    double th_mid = 0.0, h = 0.0;      // (th_min + th_max) / 2, (th_max - th_min) / 2
    double cos_mid = 1.0, sin_mid = 0.0;
    double dcos = 0.0; // cos th_min - cos th_max = 2 sin(th_mid) sin(h)
    bool thin = true;  // h <= kConeShellThinHalfWidth: weights are a delta
};

// Bounds clamped to [0, pi], th_max to >= th_min; a NaN th_min counts as 0, a NaN th_max as th_min.
ConeShell make_cone_shell(double th_min, double th_max);
// Centred on the mirror cone pi - theta(V) plus `shift`, half-width `half_width`, clamped.
ConeShell specular_cone_shell(glm::dvec3 view_local, double shift, double half_width);

// Angle between w and +z, in [0, pi] (atan2: accurate near both poles).
double theta_of(glm::dvec3 w);
// Omega = 2 pi (cos th_min - cos th_max).
double solid_angle(const ConeShell& s);
// The sketch's equations: z = cos th_max + xi1 (cos th_min - cos th_max), azimuth 2 pi xi2.
glm::dvec3 cone_shell_direction(const ConeShell& s, double xi1, double xi2);

// phi = theta(w) - th_mid.
double phi_of(const ConeShell& s, glm::dvec3 w);
double diffuse_weight(const ConeShell& s, glm::dvec3 w); // max(0, cos phi); 1 when thin
double specular_weight(const ConeShell& s,
                       glm::dvec3 w); // cos phi max(0, 1 - |phi|/h); 1 when thin
double lobe_weight(const ConeShell& s, Lobe lobe, glm::dvec3 w);
// Int_shell w dw / Omega in closed form; 1 when thin.
double lobe_mean_weight(const ConeShell& s, Lobe lobe);
// Int_shell w dw in closed form: 2 pi sin(th_mid)(h + sin h cos h), pi sin(th_mid)(h + sin^2 h /
// h).
double lobe_integral(const ConeShell& s, Lobe lobe);
// pdf_xi1 / Omega; 0 for Omega == 0 (a delta).
double solid_angle_pdf(const ConeShell& s, double pdf_xi1);
// q = w / (mean pdf_xi1); 1 when thin.
double sample_weight(const ConeShell& s, Lobe lobe, glm::dvec3 w, double pdf_xi1);

} // namespace fg::model
