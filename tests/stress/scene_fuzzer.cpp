#include "stress/scene_fuzzer.h"

#include "bvh/triangle_bvh.h"
#include "core/error.h"
#include "image/image.h"
#include "render/scene_to_render.h"
#include "scene/groom_builder.h"
#include "scene/procedural_skin.h"
#include "prep/strand_prep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

namespace fg::test::stress {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

class Draw {
public:
    Draw(uint64_t seed, uint32_t index) : rng_(seed * 0x9e3779b97f4a7c15ull + index) {}
    float uniform(float lo = 0.0f, float hi = 1.0f) {
        return lo + (hi - lo) * std::uniform_real_distribution<float>(0.0f, 1.0f)(rng_);
    }
    // 10^uniform(lo, hi).
    float log_uniform(float lo_exp, float hi_exp) { return std::pow(10.0f, uniform(lo_exp, hi_exp)); }
    uint32_t integer(uint32_t lo, uint32_t hi) { // inclusive
        return std::uniform_int_distribution<uint32_t>(lo, hi)(rng_);
    }
    // Log-uniform integer in [lo, hi].
    uint32_t log_integer(uint32_t lo, uint32_t hi) {
        const float v = std::exp(uniform(std::log(float(lo)), std::log(float(hi) + 1.0f)));
        return std::clamp(uint32_t(v), lo, hi);
    }
    bool chance(float p) { return uniform() < p; }
    glm::vec3 unit() {
        const float z = uniform(-1.0f, 1.0f), phi = uniform(0.0f, 2.0f * kPi);
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        return {r * std::cos(phi), r * std::sin(phi), z};
    }
    glm::vec3 color(float hi = 1.0f) { return {uniform(0, hi), uniform(0, hi), uniform(0, hi)}; }

private:
    std::mt19937_64 rng_;
};

// Lobe bounds that hit the edges: equal, at 0 and at pi, full sphere, or anything.
void draw_bounds(Draw& d, float& th_min, float& th_max) {
    switch (d.integer(0, 5)) {
    case 0: th_min = th_max = d.uniform(0.0f, kPi); break;
    case 1: th_min = 0.0f; th_max = d.chance(0.5f) ? 0.0f : d.uniform(0.0f, kPi); break;
    case 2: th_max = kPi; th_min = d.chance(0.5f) ? kPi : d.uniform(0.0f, kPi); break;
    case 3: th_min = 0.0f; th_max = kPi; break;
    default:
        th_min = d.uniform(0.0f, kPi);
        th_max = std::min(kPi, th_min + d.uniform(0.0f, kPi));
    }
}

image::Environment draw_environment(Draw& d, std::ostringstream& desc) {
    const float intensity = d.chance(0.2f) ? 1.0f : d.log_uniform(-3.0f, 3.0f);
    const uint32_t kind = d.integer(0, 2);
    if (kind == 0) {
        const glm::vec3 c = d.color(d.log_uniform(-2.0f, 2.0f));
        desc << " env=constant(" << c.x << "," << c.y << "," << c.z << ")x" << intensity;
        return image::constant_environment(c, intensity);
    }
    if (kind == 1) {
        image::SkyColors s;
        s.zenith = d.color(2.0f);
        s.horizon = d.color(2.0f);
        s.ground = d.color(2.0f);
        desc << " env=sky x" << intensity;
        return image::sky_environment(s, intensity);
    }
    // A small map, some texels corrupt (sanitized on load) and some very bright.
    const int w = int(d.integer(1, 16)) * 2, h = int(d.integer(1, 8));
    image::Image img(w, h);
    const float inf = std::numeric_limits<float>::infinity();
    const float bad[] = {std::nanf(""), inf, -inf, -1.0f, 1e30f, 1e6f, 0.0f};
    const float bad_fraction = d.chance(0.5f) ? 0.0f : d.uniform(0.0f, 0.5f);
    const float scale = d.log_uniform(-2.0f, 3.0f);
    for (const char* name : {"R", "G", "B"}) {
        std::vector<float>& v = img.add(name, image::SampleType::Float).values;
        for (float& x : v) x = d.chance(bad_fraction) ? bad[d.integer(0, 6)] : d.uniform(0.0f, scale);
    }
    const float rotation = d.uniform(-720.0f, 720.0f);
    desc << " env=map(" << w << "x" << h << ",bad=" << bad_fraction << ",scale=" << scale
         << ",rot=" << rotation << ")x" << intensity;
    return image::map_environment(img, "fuzz map", intensity, rotation);
}

struct Surface {
    glm::vec3 p, n, tangent;
};

// A point on the skin (or in a unit box without one) with its normal and a tangent.
Surface draw_root(Draw& d, int skin_kind, float radius, glm::vec3 fixed_normal) {
    Surface s;
    if (skin_kind == 1) {
        s.n = d.unit();
        s.p = radius * s.n;
    } else if (skin_kind == 2) {
        s.n = {0.0f, 1.0f, 0.0f};
        s.p = {d.uniform(-radius, radius), 0.0f, d.uniform(-radius, radius)};
    } else {
        s.n = fixed_normal;
        s.p = {d.uniform(-radius, radius), d.uniform(-radius, radius), d.uniform(-radius, radius)};
    }
    const glm::vec3 a = std::abs(s.n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    s.tangent = glm::normalize(glm::cross(s.n, a));
    return s;
}

} // namespace

std::unique_ptr<FuzzScene> make_fuzz_scene(uint64_t seed, uint32_t index) {
    auto f = std::make_unique<FuzzScene>();
    f->seed = seed;
    f->index = index;
    Draw d(seed, index);
    std::ostringstream desc;
    desc.precision(9);

    // Skin: none, a sphere or a plane (both of half-size `radius`, centred at the origin).
    const int skin_kind = int(d.integer(0, 2));
    const float radius = d.log_uniform(-1.0f, 1.0f);
    const glm::vec3 fixed_normal = d.unit();
    if (skin_kind == 1) f->skin = scene::make_sphere({0, 0, 0}, radius, int(d.integer(0, 2)));
    if (skin_kind == 2)
        f->skin = scene::make_plane({0, 0, 0}, {2 * radius, 2 * radius}, int(d.integer(1, 4)));
    desc << "skin=" << (skin_kind == 0 ? "none" : skin_kind == 1 ? "sphere" : "plane")
         << " radius=" << radius;

    // Strands.
    const uint32_t strands = d.chance(0.05f) ? 0u : d.log_integer(1, 48);
    const float length_exp = d.uniform(-4.0f, 3.0f); // the scene's typical length, 1e-4 to 1e3
    const float kinkiness = d.chance(0.4f) ? 0.0f : d.uniform(0.0f, kPi);
    const float repeat_p = d.chance(0.6f) ? 0.0f : d.uniform(0.0f, 0.5f);
    desc << " strands=" << strands << " length=1e" << length_exp << " kink=" << kinkiness
         << " repeat=" << repeat_p;
    scene::GroomBuilder builder("fuzz groom");
    uint32_t modes[4] = {};
    for (uint32_t s = 0; s < strands; ++s) {
        const Surface root = draw_root(d, skin_kind, radius, fixed_normal);
        const float length =
            d.chance(0.1f) ? d.log_uniform(-4.0f, 3.0f) : std::pow(10.0f, length_exp + d.uniform(-0.5f, 0.5f));
        // 0 along the normal (perturbed), 1 flat on the skin, 2 piercing it, 3 anywhere.
        const uint32_t mode = d.integer(0, 3);
        ++modes[mode];
        glm::vec3 dir = mode == 0 ? glm::normalize(root.n + 0.3f * d.unit())
                        : mode == 1 ? root.tangent
                        : mode == 2 ? -root.n
                                    : d.unit();
        const uint32_t n = d.integer(2, 16);
        const float seg = length / float(n - 1);
        const float r = d.chance(0.5f) ? length * d.log_uniform(-4.0f, -1.0f) : d.log_uniform(-5.0f, -1.0f);
        std::vector<glm::vec3> points{root.p};
        std::vector<float> radii{r};
        for (uint32_t i = 1; i < n; ++i) {
            if (kinkiness > 0.0f && d.chance(0.5f)) {
                const glm::vec3 axis = glm::normalize(glm::cross(dir, d.unit()) + glm::vec3(1e-6f));
                const float a = d.uniform(-kinkiness, kinkiness);
                dir = glm::normalize(dir * std::cos(a) + glm::cross(axis, dir) * std::sin(a));
            }
            glm::vec3 p = points.back() + seg * dir;
            if (d.chance(repeat_p)) // exactly repeated, or a float ulp away
                p = d.chance(0.5f) ? points.back()
                                   : glm::vec3(std::nextafter(points.back().x, 1e30f), points.back().y,
                                               points.back().z);
            points.push_back(p);
            radii.push_back(d.chance(0.1f) ? 0.0f : r * d.uniform(0.5f, 1.0f));
        }
        builder.add_strand(points, radii);
    }
    desc << " modes(normal,flat,pierce,any)=" << modes[0] << "," << modes[1] << "," << modes[2]
         << "," << modes[3];
    std::optional<scene::Groom> groom;
    if (builder.strand_count() > 0) groom = builder.finish();
    f->all_strands_dropped = strands > 0 && !groom;

    // Occlusion layer.
    scene::Occlusion occ;
    if (d.chance(0.3f)) occ.thickness = std::pow(10.0f, length_exp + d.uniform(-2.0f, 1.0f));
    if (!f->skin) {
        occ.normal = d.chance(0.5f) ? scene::OcclusionNormal::Fixed : scene::OcclusionNormal::RootTangent;
        occ.fixed_normal = fixed_normal;
    }
    desc << " thickness=" << (occ.thickness ? std::to_string(*occ.thickness) : "derived");
    std::optional<bvh::Bvh> skin_bvh;
    if (f->skin) skin_bvh = bvh::build_triangle_bvh(*f->skin);
    if (groom) {
        scene::HairInput in;
        in.groom = &*groom;
        in.seed = seed ^ index;
        if (f->skin) {
            in.skin = &*f->skin;
            in.skin_bvh = &*skin_bvh;
        }
        const scene::PreparedHair prepared = scene::prepare_hair(std::span(&in, 1), occ);
        f->hair = render::hair_arrays(prepared);
        f->groom = prepared.hair;
    }

    f->environment = draw_environment(d, desc);

    // Material.
    render::HairMaterial& m = f->scene.hair_material;
    m.kd = d.color();
    m.ks = d.chance(0.2f) ? glm::vec3(0.0f) : d.color();
    draw_bounds(d, m.diffuse_th_min, m.diffuse_th_max);
    const float widths[] = {0.0f, 1e-6f, kPi / 2, kPi};
    m.specular_half_width = d.chance(0.4f) ? widths[d.integer(0, 3)] : d.uniform(0.0f, kPi / 2);
    m.specular_shift = d.uniform(-0.5f, 0.5f);
    m.diffuse_importance = d.chance(0.5f);
    m.specular_importance = d.chance(0.5f);
    m.model = d.chance(0.2f) ? render::LobeModel::KajiyaKay : render::LobeModel::ConeShell;
    m.kk_exponent = d.log_uniform(0.0f, 3.0f);
    f->scene.skin_albedo = d.color();
    desc << " kd=" << m.kd.x << "," << m.kd.y << "," << m.kd.z << " ks=" << m.ks.x << "," << m.ks.y
         << "," << m.ks.z << " th=" << m.diffuse_th_min << ".." << m.diffuse_th_max
         << " spec_hw=" << m.specular_half_width << " shift=" << m.specular_shift
         << " dIS=" << m.diffuse_importance << " sIS=" << m.specular_importance
         << " model=" << (m.model == render::LobeModel::KajiyaKay ? "kk" : "cone")
         << " kk_n=" << m.kk_exponent;

    render::OcclusionSettings& o = f->scene.occlusion;
    const uint32_t mode = d.integer(0, 5);
    o.mode = mode == 0 ? render::OcclusionMode::None
             : mode == 1 ? render::OcclusionMode::Raytraced
                         : render::OcclusionMode::Volumetric;
    const uint32_t dk = d.integer(0, 3);
    o.density = dk == 0 ? 0.0f : dk == 1 ? 1e6f : d.log_uniform(-3.0f, 3.0f);
    o.skin = d.chance(0.7f);
    // The auto layer (bake and calibration on whatever groom was drawn), scaled 0 to 1e3.
    o.density_auto = d.chance(0.5f);
    o.density_scale = d.chance(0.2f) ? 0.0f : d.log_uniform(-3.0f, 3.0f);
    desc << " occlusion=" << (mode == 0 ? "none" : mode == 1 ? "raytraced" : "volumetric")
         << " density=" << (o.density_auto ? std::string("auto") : std::to_string(o.density))
         << " scale=" << o.density_scale
         << " skin_occ=" << o.skin;

    // Quality: ray counts from 1 to 1024, cache densities from 0.01 to 1000 px per point; the
    // work (rays times cache points) is capped so that every scene stays a tiny render.
    render::Quality& q = f->quality;
    q.spp = d.chance(0.5f) ? 1u : 4u;
    q.diffuse_rays = d.log_integer(1, 1024);
    q.specular_rays = d.chance(0.2f) ? 0u : d.log_integer(1, 1024);
    q.skin_rays = d.log_integer(1, 1024);
    q.use_cache = d.chance(0.85f);
    q.cache.diffuse_density_px = d.log_uniform(-2.0f, 3.0f);
    q.cache.specular_density_px = d.log_uniform(-2.0f, 3.0f);
    q.cache.min_points = float(d.log_integer(1, 64));
    q.cache.max_points = std::max(q.cache.min_points, float(d.log_integer(1, 1024)));

    // Cameras: outside looking at the scene, inside the fur, or grazing along the skin.
    glm::vec3 lo(-radius), hi(radius);
    for (const glm::vec3& p : f->groom.points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float extent = std::max(glm::length(hi - lo), 1e-6f);
    uint32_t max_pixels = 0;
    for (uint32_t k = 0; k < kCamerasPerScene; ++k) {
        render::CameraDesc c;
        c.width = d.integer(8, 24);
        c.height = d.integer(8, 24);
        max_pixels = std::max(max_pixels, c.width * c.height);
        c.fov_y_degrees = std::clamp(d.log_uniform(0.0f, 2.25f), 1.0f, 170.0f);
        const uint32_t cam = d.integer(0, 3);
        if (cam <= 1 || f->groom.points.empty()) {
            c.target = centre;
            c.eye = centre + d.unit() * extent * d.uniform(0.6f, 4.0f);
        } else if (cam == 2) { // inside the fur, near a random point
            const glm::vec3 p = f->groom.points[d.integer(0, uint32_t(f->groom.points.size() - 1))];
            c.eye = p + d.unit() * extent * d.log_uniform(-5.0f, -1.0f);
            c.target = c.eye + d.unit();
        } else { // grazing: just above the skin (or the roots' plane), looking along it
            const Surface s = draw_root(d, skin_kind, radius, fixed_normal);
            c.eye = s.p + s.n * radius * d.log_uniform(-5.0f, -1.0f);
            c.target = c.eye + s.tangent + s.n * d.uniform(-1e-3f, 1e-3f);
        }
        const glm::vec3 view = glm::normalize(c.target - c.eye);
        c.up = glm::normalize(glm::cross(view, glm::cross(d.unit(), view)) + 1e-3f * d.unit());
        if (!(std::abs(glm::dot(c.up, view)) < 0.99f))
            c.up = std::abs(view.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        std::ostringstream cd;
        cd.precision(9);
        cd << "camera=" << (cam <= 1 ? "outside" : cam == 2 ? "inside" : "grazing") << " eye=" << c.eye.x
           << "," << c.eye.y << "," << c.eye.z << " target=" << c.target.x << "," << c.target.y << ","
           << c.target.z << " up=" << c.up.x << "," << c.up.y << "," << c.up.z
           << " fov=" << c.fov_y_degrees << " size=" << c.width << "x" << c.height;
        f->cameras.push_back(c);
        f->camera_descriptions.push_back(cd.str());
    }

    // Cap the work, so that a frame stays a fraction of a second on lavapipe: gather rays (cache
    // points, or samples in reference mode, times rays) and the skin's rays per frame.
    const double points = q.use_cache ? double(f->hair.strand_count()) * 2.0 * (q.cache.max_points * 2 + 1)
                                      : double(max_pixels) * q.spp * 2.0;
    while (points * double(q.diffuse_rays + q.specular_rays) > 3e5 &&
           q.diffuse_rays + q.specular_rays > 2) {
        q.diffuse_rays = std::max(1u, q.diffuse_rays / 2);
        q.specular_rays = q.specular_rays ? std::max(1u, q.specular_rays / 2) : 0u;
    }
    while (double(max_pixels) * q.skin_rays > 1e5 && q.skin_rays > 1) q.skin_rays /= 2;
    desc << " spp=" << q.spp << " rays(d,s,skin)=" << q.diffuse_rays << "," << q.specular_rays << ","
         << q.skin_rays << " cache=" << q.use_cache << " density_px(d,s)=" << q.cache.diffuse_density_px
         << "," << q.cache.specular_density_px << " points=" << q.cache.min_points << ".."
         << q.cache.max_points;

    f->scene.hair = &f->hair;
    f->scene.skin = f->skin ? &*f->skin : nullptr;
    f->scene.environment = &f->environment;
    f->description = desc.str();
    return f;
}

} // namespace fg::test::stress
