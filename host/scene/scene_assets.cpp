#include "scene/scene_assets.h"

#include "core/error.h"
#include "scene/file_bytes.h"
#include "scene/hair_reader.h"
#include "scene/obj_reader.h"
#include "scene/procedural_skin.h"
#include "scene/render_limits.h"
#include "scene/tfx_reader.h"
#include "scene/transform.h"

#include <functional>
#include <optional>

namespace fg::scene {
namespace {

// Runs `load`, prefixing any InputError with the scene file and the field that named the file.
template <class F> auto in_field(const Scene& scene, const std::string& field, F&& load) {
    try {
        return load();
    } catch (const InputError& e) {
        throw InputError(scene.source + ": " + field + ": " + e.what());
    }
}

double mean_strand_length(const Groom& g) {
    double total = 0;
    for (std::size_t s = 0; s < g.strand_count(); ++s)
        for (uint32_t i = g.strand_offsets[s] + 1; i < g.strand_offsets[s + 1]; ++i)
            total += glm::length(glm::dvec3(g.points[i]) - glm::dvec3(g.points[i - 1]));
    return g.strand_count() ? total / static_cast<double>(g.strand_count()) : 0.0;
}

// radius(s) = lerp(root, tip, s) * factor[i], s the arc-length fraction along the strand.
void taper_radii(Groom& g, float root, float tip, bool keep_factors) {
    for (std::size_t s = 0; s < g.strand_count(); ++s) {
        const uint32_t a = g.strand_offsets[s], b = g.strand_offsets[s + 1];
        std::vector<double> arc(b - a, 0.0);
        for (uint32_t i = a + 1; i < b; ++i)
            arc[i - a] = arc[i - a - 1] + glm::length(glm::dvec3(g.points[i]) - glm::dvec3(g.points[i - 1]));
        const double total = arc.back() > 0 ? arc.back() : 1.0;
        for (uint32_t i = a; i < b; ++i) {
            const float t = static_cast<float>(arc[i - a] / total);
            const float r = root + t * (tip - root);
            g.radii[i] = keep_factors ? r * g.radii[i] : r;
        }
    }
}

std::string file_name(const std::filesystem::path& p) { return p.filename().string(); }

Mesh load_skin(const Scene& scene, const SkinSpec& spec, std::size_t i) {
    const std::string field = "skins[" + std::to_string(i) + "]";
    Mesh m;
    switch (spec.shape) {
    case SkinShape::Obj: {
        const std::string text =
            in_field(scene, field + ".obj", [&] { return read_file_text(spec.path); });
        return parse_obj(text, spec.path.string(), spec.transform);
    }
    case SkinShape::Sphere:
        m = in_field(scene, field + ".sphere",
                     [&] { return make_sphere(spec.center, spec.radius, spec.subdivisions); });
        break;
    case SkinShape::Plane:
        m = in_field(scene, field + ".plane",
                     [&] { return make_plane(spec.center, spec.size, spec.subdivisions); });
        break;
    }
    m.source = spec.name;
    transform_mesh(m, spec.transform);
    return m;
}

Groom load_groom(Scene& scene, const GroomSpec& spec, std::size_t i, StrandDrops& drops) {
    const std::string field = "grooms[" + std::to_string(i) + "]";
    if (spec.kind == GroomKind::Procedural) {
        const Mesh& skin = scene.meshes.at(*spec.skin);
        Groom g = in_field(scene, field + ".procedural", [&] { return grow_groom(skin, spec.grow); });
        g.source = spec.name;
        return g;
    }
    const bool tfx = spec.kind == GroomKind::Tfx;
    const std::vector<std::byte> bytes =
        in_field(scene, field + (tfx ? ".tfx" : ".hair"), [&] { return read_file_bytes(spec.path); });
    Groom g = tfx ? parse_tfx(bytes, spec.path.string(), &drops)
                  : parse_hair(bytes, spec.path.string(), &drops);
    const glm::mat4 m = spec.transform ? *spec.transform
                        : spec.skin    ? scene.skins[*spec.skin].transform
                                       : glm::mat4(1.0f);
    transform_groom(g, m);
    if (spec.root_radius) {
        taper_radii(g, *spec.root_radius, spec.tip_radius.value_or(*spec.root_radius), tfx);
    } else if (tfx) {
        // TressFX has no absolute radius (its thickness is a per-strand factor): derive one.
        const float root = kDefaultRootRadiusPerLength * static_cast<float>(mean_strand_length(g));
        taper_radii(g, root, kDefaultTipPerRootRadius * root, true);
    }
    return g;
}

} // namespace

std::string with_commas(uint64_t v) {
    std::string s = std::to_string(v);
    for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
    return s;
}

namespace {

// The strands the scene renders, and the children block that adds the most of them (if any).
struct StrandTally {
    uint64_t strands = 0;
    std::optional<std::size_t> children_groom;
};
StrandTally rendered_strands(const Scene& scene) {
    StrandTally t;
    for (std::size_t i = 0; i < scene.grooms.size(); ++i) {
        const ChildParams& c = scene.grooms[i].children;
        const uint64_t guides = scene.groom_data[i].strand_count();
        if (c.count == 0 || c.keep_guides) t.strands += guides;
        if (c.count > 0) t.strands += uint64_t(c.count) * guides, t.children_groom = i;
    }
    return t;
}

} // namespace

void check_cache_budget(const Scene& scene, bool cache, bool specular) {
    if (!cache || !scene.assets_loaded) return;
    uint64_t n = 2; // N of the cache plan's level for n = min_points
    while (n <= scene.render.min_points) n *= 2;
    const uint64_t per_strand = (n + 1) * (specular ? 2 : 1) * kCacheEntryBytes;
    const StrandTally t = rendered_strands(scene);
    if (t.strands * per_strand <= kMaxStorageBufferBytes) return;
    std::string where = scene.source + ": ";
    std::string fit;
    if (t.children_groom) {
        const std::size_t i = *t.children_groom;
        const uint64_t guides = scene.groom_data[i].strand_count();
        const uint64_t count = scene.grooms[i].children.count;
        const uint64_t others = t.strands - count * guides;
        const uint64_t room = kMaxStorageBufferBytes / per_strand;
        where += "grooms[" + std::to_string(i) + "].children.count: " + std::to_string(count) +
                 " children per guide: ";
        fit = "; at most " + std::to_string(room > others ? (room - others) / guides : 0) +
              " children per guide fit";
    }
    throw InputError(where + with_commas(t.strands) + " strands need at least " +
                     std::to_string((t.strands * per_strand) >> 20) +
                     " MiB of shading-cache entries (" + std::to_string(per_strand / kCacheEntryBytes) +
                     " per strand at min_points " + std::to_string(scene.render.min_points) +
                     (specular ? ", diffuse and specular" : "") +
                     ", when every strand is in the frame), more than the 128 MiB storage-buffer "
                     "budget (lavapipe's maxStorageBufferRange)" + fit +
                     " (--min-points 1 or --specular-rays 0 lower the need)");
}

void load_scene_assets(Scene& scene) {
    scene.meshes.clear();
    scene.groom_data.clear();
    scene.groom_drops.clear();
    scene.warnings.clear();
    scene.child_data.clear(); // prep/child_strands.h: add_children, after this
    scene.child_stats.clear();
    for (std::size_t i = 0; i < scene.skins.size(); ++i) {
        scene.meshes.push_back(load_skin(scene, scene.skins[i], i));
        const Mesh& m = scene.meshes.back();
        if (m.dropped_triangles > 0)
            scene.warnings.push_back(
                (scene.skins[i].shape == SkinShape::Obj ? file_name(scene.skins[i].path) : m.source) +
                ": dropped " + std::to_string(m.dropped_triangles) +
                (m.dropped_triangles == 1 ? " triangle" : " triangles") +
                " (degenerate, non-finite or bad indices)");
        if (m.triangles.empty())
            throw InputError(scene.source + ": skins[" + std::to_string(i) + "]: '" +
                             scene.skins[i].name + "' has no usable triangles");
    }
    for (std::size_t i = 0; i < scene.grooms.size(); ++i) {
        StrandDrops drops;
        scene.groom_data.push_back(load_groom(scene, scene.grooms[i], i, drops));
        scene.groom_drops.push_back(drops);
        if (drops.total() > 0) {
            const GroomSpec& g = scene.grooms[i];
            scene.warnings.push_back(
                (g.kind == GroomKind::Procedural ? g.name : file_name(g.path)) + ": dropped " +
                drops.summary());
        }
    }
    if (scene.environment.kind == EnvironmentKind::File) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(scene.environment.path, ec))
            throw InputError(scene.source + ": environment.path: cannot read '" +
                             scene.environment.path.string() + "': no such file");
    }
    scene.assets_loaded = true;
}

} // namespace fg::scene
