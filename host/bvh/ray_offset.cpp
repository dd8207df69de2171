#include "bvh/ray_offset.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace fg::bvh {

glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& n) {
    constexpr float kOrigin = 1.0f / 32.0f;
    constexpr float kFloatScale = 1.0f / 65536.0f;
    constexpr float kIntScale = 256.0f;
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        const int32_t ulps = static_cast<int32_t>(kIntScale * n[i]);
        // Adding ulps to the bit pattern moves away from zero for positive p, so flip for negative.
        const int32_t bits = std::bit_cast<int32_t>(p[i]) + (p[i] < 0.0f ? -ulps : ulps);
        out[i] = std::abs(p[i]) < kOrigin ? p[i] + kFloatScale * n[i] : std::bit_cast<float>(bits);
    }
    return out;
}

} // namespace fg::bvh
