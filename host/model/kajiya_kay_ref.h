#pragma once
// Double-precision reference of the Kajiya-Kay lobes (docs/model.md 1.4), hair frame z = tangent:
// diffuse sin theta, specular max(0, cos(theta - (pi - theta(V))))^n, uniform sphere sampling.
// GLSL: shaders/lib/kajiya_kay.glsl.
#include <glm/glm.hpp>

namespace fg::model {

double kajiya_kay_diffuse_weight(glm::dvec3 w);
double kajiya_kay_specular_weight(glm::dvec3 w, glm::dvec3 view_local, double exponent);
double kajiya_kay_diffuse_mean();                     // over the sphere: pi / 4
glm::dvec3 kajiya_kay_sample(double xi1, double xi2); // uniform over the sphere
double kajiya_kay_pdf();                              // 1 / (4 pi)

} // namespace fg::model
