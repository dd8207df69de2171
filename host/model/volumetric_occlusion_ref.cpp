#include "model/volumetric_occlusion_ref.h"

#include <algorithm>
#include <cmath>

namespace fg::model {

double volumetric_transmittance(double h, double mu, double density) {
    const double hc = std::clamp(h, 0.0, 1.0);
    const double thickness = mu > 0.0 ? 1.0 - hc : hc;
    if (density * thickness == 0.0) return 1.0;
    if (mu == 0.0) return 0.0;
    return std::exp(-density * thickness / std::abs(mu));
}

double layer_transmittance(double above, double total, double mu, double scale) {
    const double area = mu > 0.0 ? above : std::max(total - above, 0.0);
    if (scale * area == 0.0) return 1.0;
    if (mu == 0.0) return 0.0;
    return std::exp(-scale * area / std::abs(mu));
}

} // namespace fg::model
