#include "image/environment.h"

#include "core/error.h"
#include "image/exr_reader.h"
#include "image/hdr_reader.h"
#include "image/image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <system_error>

namespace fg::image {
namespace {

std::string format_float(float v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

void check_scale(const std::string& source, float intensity, float rotation_degrees) {
    if (!(intensity >= 0.0f && intensity <= kMaxEnvironmentIntensity))
        throw InputError(source + ": environment intensity must be in [0, " +
                         format_float(kMaxEnvironmentIntensity) + "], got " +
                         format_float(intensity));
    if (!std::isfinite(rotation_degrees))
        throw InputError(source + ": environment rotation must be finite, got " +
                         format_float(rotation_degrees));
}

void check_color(const std::string& source, const char* what, glm::vec3 c) {
    for (int i = 0; i < 3; ++i)
        if (!(c[i] >= 0.0f && c[i] <= kMaxEnvironmentRadiance))
            throw InputError(source + ": " + what + " must be in [0, " +
                             format_float(kMaxEnvironmentRadiance) + "], got (" +
                             format_float(c.x) + ", " + format_float(c.y) + ", " +
                             format_float(c.z) + ")");
}

// NaN and negative -> 0, +Inf and huge -> kMaxEnvironmentRadiance; true if anything changed.
bool sanitize(float& v) {
    if (std::isnan(v) || v < 0.0f) {
        v = 0.0f;
        return true;
    }
    if (v > kMaxEnvironmentRadiance) {
        v = kMaxEnvironmentRadiance;
        return true;
    }
    return false;
}

// Texel-area-weighted mean: row j covers the band between polar angles pi j / H and
// pi (j + 1) / H, whose share of the sphere is (cos - cos) / 2.
glm::vec3 map_mean(const Environment& env) {
    glm::dvec3 sum{0.0};
    for (int j = 0; j < env.height; ++j) {
        const double weight = 0.5 * (std::cos(std::numbers::pi * j / env.height) -
                                     std::cos(std::numbers::pi * (j + 1) / env.height));
        glm::dvec3 row{0.0};
        for (int i = 0; i < env.width; ++i)
            row += glm::dvec3(env.texels[std::size_t(j) * std::size_t(env.width) + std::size_t(i)]);
        sum += row * (weight / env.width);
    }
    return glm::vec3(sum);
}

} // namespace

Environment constant_environment(glm::vec3 radiance, float intensity) {
    Environment env;
    env.kind = EnvironmentKind::Constant;
    env.source = "constant environment";
    check_scale(env.source, intensity, 0.0f);
    check_color(env.source, "colour", radiance);
    env.intensity = intensity;
    env.constant = radiance;
    env.max_texel = radiance;
    env.mean_texel = radiance;
    env.is_constant = true;
    return env;
}

Environment sky_environment(const SkyColors& colors, float intensity) {
    Environment env;
    env.kind = EnvironmentKind::Sky;
    env.source = "sky";
    check_scale(env.source, intensity, 0.0f);
    check_color(env.source, "sky zenith colour", colors.zenith);
    check_color(env.source, "sky horizon colour", colors.horizon);
    check_color(env.source, "sky ground colour", colors.ground);
    env.intensity = intensity;
    env.sky = colors;
    env.max_texel = glm::max(colors.zenith, glm::max(colors.horizon, colors.ground));
    // Uniform over the sphere is uniform in y; smoothstep averages 1/2 over [0, 1].
    env.mean_texel = 0.5f * colors.horizon + 0.25f * (colors.zenith + colors.ground);
    env.is_constant = colors.zenith == colors.horizon && colors.horizon == colors.ground;
    return env;
}

Environment map_environment(const Image& map, const std::string& source, float intensity,
                            float rotation_degrees) {
    check_scale(source, intensity, rotation_degrees);
    const std::array<const char*, 3> names{"R", "G", "B"};
    std::array<const std::vector<float>*, 3> planes{};
    for (std::size_t c = 0; c < 3; ++c) {
        const Channel* ch = map.find(names[c]);
        if (!ch || ch->type == SampleType::Uint)
            throw InputError(source + ": no R, G, B channels for an environment map (channels: " +
                             map.channel_list() + ")");
        planes[c] = &ch->values;
    }
    Environment env;
    env.kind = EnvironmentKind::Map;
    env.source = source;
    env.intensity = intensity;
    env.rotation_degrees = rotation_degrees;
    env.width = map.width;
    env.height = map.height;
    env.texels.resize(map.pixel_count());
    glm::vec3 lo{kMaxEnvironmentRadiance}, hi{0.0f};
    for (std::size_t i = 0; i < env.texels.size(); ++i) {
        glm::vec4 t{(*planes[0])[i], (*planes[1])[i], (*planes[2])[i], 1.0f};
        bool changed = false;
        for (int c = 0; c < 3; ++c) changed = sanitize(t[c]) || changed;
        env.replaced_texels += changed ? 1 : 0;
        env.texels[i] = t;
        lo = glm::min(lo, glm::vec3(t));
        hi = glm::max(hi, glm::vec3(t));
    }
    if (env.replaced_texels > 0)
        env.warnings.push_back("warning: " + source + ": " + std::to_string(env.replaced_texels) +
                               " texel" + (env.replaced_texels == 1 ? " was" : "s were") +
                               " NaN/Inf/negative/huge and " +
                               (env.replaced_texels == 1 ? "was" : "were") +
                               " replaced (NaN and negative by 0, above " +
                               format_float(kMaxEnvironmentRadiance) + " by " +
                               format_float(kMaxEnvironmentRadiance) + ")");
    env.max_texel = hi;
    env.is_constant = lo == hi;
    env.mean_texel = env.is_constant ? hi : map_mean(env);
    return env;
}

Environment load_environment(const std::filesystem::path& path, float intensity,
                             float rotation_degrees) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path.string() + ": no such file");
    std::array<char, 4> head{};
    std::ifstream in(path, std::ios::binary);
    in.read(head.data(), head.size());
    const bool exr = in.gcount() == 4 && head == std::array<char, 4>{0x76, 0x2f, 0x31, 0x01};
    const bool hdr = in.gcount() >= 2 && head[0] == '#' && head[1] == '?';
    if (!exr && !hdr)
        throw InputError(path.string() +
                         ": not an environment map (neither OpenEXR nor Radiance HDR)");
    const Image map = exr ? read_exr(path) : read_hdr(path);
    return map_environment(map, path.string(), intensity, rotation_degrees);
}

} // namespace fg::image
