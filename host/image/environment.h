#pragma once
// The lighting environment: radiance arriving from every direction at infinity. One of
//   constant  one colour everywhere
//   sky       the default: an analytic, sun-less gradient from the ground colour below the
//             horizon through the horizon colour to the zenith colour (environment_radiance.h)
//   map       a lat-long (equirectangular) map read from OpenEXR or Radiance .hdr
// each scaled by `intensity`, the map turned by `rotation_degrees` about +y. Direction
// conventions: shaders/shared/environment_layout.h.
//
// Map texels are sanitized on load: NaN and negative components become 0, +Inf and anything
// above kMaxEnvironmentRadiance is clamped to it; the number of texels changed is kept and
// reported as a warning.
#include <glm/glm.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace fg::image {

struct Image;

enum class EnvironmentKind { Constant, Sky, Map };

// Radiance no real map needs (the sun in a linear HDR is around 1e5); values above it are
// corrupt data and would only produce fireflies.
inline constexpr float kMaxEnvironmentRadiance = 1e6f;
// With it, no lookup exceeds 1e12, so sums of thousands of rays stay far inside float's range
// (the scene format's limits, docs/scene-format.md, are the same).
inline constexpr float kMaxEnvironmentIntensity = 1e6f;

struct SkyColors {
    glm::vec3 zenith{0.35f, 0.55f, 1.0f};
    glm::vec3 horizon{1.0f, 1.0f, 1.0f};
    glm::vec3 ground{0.3f, 0.27f, 0.24f};
};

struct Environment {
    EnvironmentKind kind = EnvironmentKind::Sky;
    std::string source = "sky"; // file name, or "sky" / "constant", for messages
    float intensity = 1.0f;
    float rotation_degrees = 0.0f;
    glm::vec3 constant{1.0f}; // Constant
    SkyColors sky;            // Sky

    // Map: width * height texels, row-major, row 0 at the zenith; RGBA32F as the GPU reads
    // them (A unused, 1).
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> texels;
    std::size_t replaced_texels = 0;   // by sanitization
    std::vector<std::string> warnings; // "warning: sky.exr: 3 texels were ..."

    // Without intensity, per channel: the largest radiance any lookup can return (bilinear
    // weights and the sky's blend are convex) and the solid-angle-weighted mean over the sphere.
    glm::vec3 max_texel{1.0f};
    glm::vec3 mean_texel{1.0f};
    // Every direction has the same radiance (a constant, a uniform sky or a uniform map): the
    // renderer can use mean_radiance() and skip visibility-independent lookups.
    bool is_constant = false;

    glm::vec3 max_radiance() const { return max_texel * intensity; }
    glm::vec3 mean_radiance() const { return mean_texel * intensity; }
};

// intensity must be in [0, kMaxEnvironmentIntensity], rotation finite, colours in
// [0, kMaxEnvironmentRadiance]: fg::InputError naming `source` otherwise.
Environment constant_environment(glm::vec3 radiance, float intensity = 1.0f);
Environment sky_environment(const SkyColors& colors = {}, float intensity = 1.0f);
// From the R, G, B channels of `map` (other channels ignored); fg::InputError naming
// `source` when they are missing.
Environment map_environment(const Image& map, const std::string& source, float intensity = 1.0f,
                            float rotation_degrees = 0.0f);
// Reads an OpenEXR or Radiance .hdr file (told apart by their first bytes, not the name).
Environment load_environment(const std::filesystem::path& path, float intensity = 1.0f,
                             float rotation_degrees = 0.0f);

} // namespace fg::image
