#include "prep/strand_prep.h"

#include "bvh/closest_point.h"
#include "bvh/triangle_bvh.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "model/frame_ref.h"
#include "prep/skin_clearance.h"
#include "prep/skin_fit.h"
#include "prep/surface_frame.h"
#include "scene/catmull_rom.h"
#include "scene/stable_random.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

namespace fg::scene {
namespace {

// `v` made perpendicular to the unit `t`, or nullopt-like zero when (nearly) parallel.
glm::dvec3 perpendicular_part(const glm::dvec3& v, const glm::dvec3& t) {
    const glm::dvec3 p = v - glm::dot(v, t) * t;
    const double len = glm::length(p);
    return len > 1e-9 * glm::length(v) && len > 0 ? p / len : glm::dvec3(0.0);
}

struct SkinAtRoot {
    glm::dvec3 normal;
    glm::dvec3 tangent; // surface tangent (first triangle edge in the tangent plane)
    double distance;
};

SkinAtRoot skin_at(const Mesh& skin, const bvh::SurfacePoint& sp) {
    const glm::uvec3 t = skin.triangles[sp.triangle];
    const glm::dvec3 p0 = skin.positions[t.x], p1 = skin.positions[t.y];
    const glm::dvec3 n = glm::normalize(skin_direction_at(skin, sp));
    glm::dvec3 e = perpendicular_part(p1 - p0, n);
    if (glm::dot(e, e) == 0.0) e = any_perpendicular(n);
    return {n, e, static_cast<double>(sp.distance)};
}

// The strand's direction at its root: its first segment of non-zero length (a point lifted onto
// the skin can land on the root), else `fallback`.
glm::dvec3 first_direction(const std::vector<glm::dvec3>& p, const glm::dvec3& fallback) {
    for (std::size_t i = 1; i < p.size(); ++i)
        if (p[i] != p[0]) return glm::normalize(p[i] - p[0]);
    return fallback;
}

// A groom's strands after refinement and the skin fit, every strand in a slot of its own
// (the refined point counts), with its root's closest skin point, computed on all host threads:
// the closest skin points are the cost (the root's of every strand; with the fit, every later
// point's of a strand not proved clear of its skin, prep/skin_clearance.h).
struct ShapedStrands {
    std::vector<glm::vec3> points;
    std::vector<float> radii;
    std::vector<std::size_t> offsets;
    std::vector<bvh::SurfacePoint> roots; // with a skin: of each root as authored
    std::size_t refined = 0, moved = 0, lifted = 0, cleared = 0;
};

// planes: skin_planes(*in.skin, *in.skin_bvh) when the strands are fitted to a skin (else unused).
ShapedStrands shape_strands(const HairInput& in, const SkinPlanes& planes, const PrepOptions& options) {
    const Groom& g = *in.groom;
    const bool fit = in.skin && in.fit_to_skin;
    ShapedStrands f;
    f.offsets.assign(g.strand_count() + 1, 0);
    for (std::size_t s = 0; s < g.strand_count(); ++s) {
        const std::size_t n = g.point_count(s), m = refined_point_count(n, options.min_points);
        f.offsets[s + 1] = f.offsets[s] + m;
        f.refined += m != n;
    }
    f.points.resize(f.offsets.back());
    f.radii.resize(f.offsets.back());
    if (in.skin) f.roots.resize(g.strand_count());
    std::vector<uint8_t> flags(g.strand_count(), 0); // 1: moved, 2: cleared
    std::vector<uint32_t> lifted(g.strand_count(), 0);
    parallel_for(g.strand_count(), [&](std::size_t s) {
        thread_local std::vector<glm::vec3> refined;
        thread_local std::vector<float> refined_radii;
        thread_local std::vector<glm::dvec3> dpoints;
        const uint32_t a = g.strand_offsets[s], n = g.strand_offsets[s + 1] - a;
        std::span<const glm::vec3> pts(g.points.data() + a, n);
        std::span<const float> rad(g.radii.data() + a, n);
        if (refined_point_count(n, options.min_points) != n) {
            catmull_rom_refine(pts, rad, (refined_point_count(n, options.min_points) - 1) / (n - 1),
                               refined, refined_radii);
            pts = refined;
            rad = refined_radii;
        }
        std::copy(rad.begin(), rad.end(), f.radii.begin() + static_cast<std::ptrdiff_t>(f.offsets[s]));
        if (in.skin) f.roots[s] = bvh::closest_point(*in.skin_bvh, *in.skin, pts[0]);
        if (!fit) {
            std::copy(pts.begin(), pts.end(), f.points.begin() + static_cast<std::ptrdiff_t>(f.offsets[s]));
            return;
        }
        dpoints.assign(pts.begin(), pts.end());
        const SkinFit sf = fit_strand_to_skin(dpoints, rad, f.roots[s], *in.skin, *in.skin_bvh, &planes);
        flags[s] = uint8_t((sf.moved ? 1 : 0) | (sf.cleared ? 2 : 0));
        lifted[s] = static_cast<uint32_t>(sf.lifted);
        for (std::size_t i = 0; i < dpoints.size(); ++i) f.points[f.offsets[s] + i] = glm::vec3(dpoints[i]);
    }, 0);
    for (std::size_t s = 0; s < g.strand_count(); ++s)
        f.moved += flags[s] & 1, f.cleared += flags[s] >> 1, f.lifted += lifted[s];
    return f;
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

} // namespace

PreparedHair prepare_hair(std::span<const HairInput> inputs, const Occlusion& occlusion,
                          const PrepOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    PreparedHair out;
    out.hair.source = "prepared hair";
    out.hair.strand_offsets.push_back(0);
    std::vector<double> raw_heights; // per point, unnormalized
    std::vector<double> strand_reach; // per strand: greatest height along N_O
    double root_distance_sum = 0;
    // The skin fit's planes and cones depend on the mesh and its BVH: built once for the grooms
    // (and the guides and children of one groom) that share a skin.
    std::map<std::pair<const Mesh*, const bvh::Bvh*>, SkinPlanes> planes;
    const SkinPlanes no_planes;

    for (std::size_t gi = 0; gi < inputs.size(); ++gi) {
        const HairInput& in = inputs[gi];
        const Groom& g = *in.groom;
        if (in.skin && !in.skin_bvh) throw std::invalid_argument("prepare_hair: a skin needs its BVH");
        out.stats.points_in += g.points.size();
        const SkinPlanes* in_planes = &no_planes;
        if (in.skin && in.fit_to_skin) {
            auto [at, added] = planes.try_emplace(std::pair{in.skin, in.skin_bvh});
            if (added) at->second = skin_planes(*in.skin, *in.skin_bvh);
            in_planes = &at->second;
        }
        const ShapedStrands shaped = shape_strands(in, *in_planes, options);
        if (out.hair.points.size() + shaped.points.size() > std::numeric_limits<uint32_t>::max())
            throw InputError("prepared hair: more than 2^32 points in the scene");
        out.stats.refined_strands += shaped.refined;
        out.stats.roots_moved += shaped.moved;
        out.stats.points_lifted += shaped.lifted;
        out.stats.strands_cleared += shaped.cleared;
        // Each strand's frame, arc length and heights on all host threads, into the slots its
        // refined points take; the sums over strands after, in strand order: the same bits on
        // any thread count.
        const std::size_t strands = g.strand_count(), first_point = out.hair.points.size(),
                          first_strand = out.lengths.size(), points = shaped.offsets.back();
        auto grow = [](auto& v, std::size_t by) { v.resize(v.size() + by); };
        grow(out.hair.points, points), grow(out.hair.radii, points), grow(out.tangents, points);
        grow(out.frame_x, points), grow(out.arc, points), grow(raw_heights, points);
        grow(strand_reach, strands), grow(out.occlusion_normals, strands), grow(out.lengths, strands);
        std::vector<double> root_distance(in.skin ? strands : 0);
        parallel_for(strands, [&](std::size_t s) {
            thread_local std::vector<glm::dvec3> dpoints;
            thread_local std::vector<double> arc;
            const auto a = static_cast<std::ptrdiff_t>(shaped.offsets[s]);
            const std::size_t n = shaped.offsets[s + 1] - shaped.offsets[s], o = first_point + shaped.offsets[s];
            std::span<const float> rad(shaped.radii.data() + a, n);
            dpoints.assign(shaped.points.begin() + a, shaped.points.begin() + a + static_cast<std::ptrdiff_t>(n));
            std::optional<SkinAtRoot> at;
            if (in.skin) {
                at = skin_at(*in.skin, shaped.roots[s]); // the root as authored
                root_distance[s] = at->distance;
            }
            const glm::dvec3 root = dpoints[0];
            const glm::dvec3 t0 = first_direction(dpoints, at ? at->normal : glm::dvec3(0, 0, 1));

            // N_O and the surface tangent that starts the frame.
            glm::dvec3 n_o = t0, surface_tangent(0.0);
            if (at) {
                surface_tangent = at->tangent;
                if (occlusion.normal == OcclusionNormal::Skin) n_o = at->normal;
            }
            if (occlusion.normal == OcclusionNormal::Fixed) n_o = glm::dvec3(occlusion.fixed_normal);
            if (occlusion.normal == OcclusionNormal::RootTangent) n_o = t0;

            glm::dvec3 x0 = perpendicular_part(surface_tangent, t0);
            if (glm::dot(x0, x0) == 0.0) x0 = any_perpendicular(t0);
            const std::vector<model::Frame> frames = model::rotation_minimizing_frames(dpoints, x0);

            double length = 0;
            arc.assign(n, 0.0);
            for (std::size_t i = 1; i < n; ++i)
                arc[i] = length += glm::length(dpoints[i] - dpoints[i - 1]);
            double reach = 0;
            for (std::size_t i = 0; i < n; ++i) {
                out.hair.points[o + i] = glm::vec3(dpoints[i]);
                out.hair.radii[o + i] = rad[i];
                out.tangents[o + i] = glm::vec3(frames[i].t);
                out.frame_x[o + i] = glm::vec3(frames[i].x);
                out.arc[o + i] = static_cast<float>(length > 0 ? arc[i] / length : 0.0);
                const double h = glm::dot(dpoints[i] - root, n_o);
                raw_heights[o + i] = h;
                reach = std::max(reach, h);
            }
            strand_reach[first_strand + s] = reach;
            out.occlusion_normals[first_strand + s] = glm::vec3(n_o);
            out.lengths[first_strand + s] = static_cast<float>(length);
        }, 0);
        for (std::size_t s = 0; s < strands; ++s) {
            out.hair.strand_offsets.push_back(static_cast<uint32_t>(first_point + shaped.offsets[s + 1]));
            out.seeds.push_back(strand_seed(in.seed, s));
            out.groom_of_strand.push_back(static_cast<uint32_t>(gi));
        }
        for (double d : root_distance) {
            root_distance_sum += d;
            out.stats.max_root_distance = std::max(out.stats.max_root_distance, d);
            ++out.stats.roots_on_skin;
        }
        (in.children ? out.stats.child_strands : out.stats.guide_strands) += strands;
    }

    double thickness = 0;
    if (occlusion.thickness) {
        thickness = *occlusion.thickness;
    } else {
        out.thickness_derived = true;
        thickness = percentile(strand_reach, options.thickness_percentile);
        // Strands lying flat (or growing into the skin) reach no height: fall back to length.
        if (!(thickness > 0)) {
            std::vector<double> lengths(out.lengths.begin(), out.lengths.end());
            thickness = percentile(lengths, options.thickness_percentile);
        }
        if (!(thickness > 0)) thickness = 1;
    }
    out.layer_thickness = static_cast<float>(thickness);
    out.heights.reserve(raw_heights.size());
    for (double h : raw_heights) out.heights.push_back(static_cast<float>(h / thickness));

    out.stats.strands = out.hair.strand_count();
    out.stats.points_out = out.hair.points.size();
    out.stats.mean_root_distance =
        out.stats.roots_on_skin ? root_distance_sum / static_cast<double>(out.stats.roots_on_skin) : 0.0;
    out.stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

std::vector<bvh::Bvh> build_skin_bvhs(const Scene& scene) {
    std::vector<bvh::Bvh> built(scene.meshes.size());
    for (const GroomSpec& g : scene.grooms)
        if (g.skin && built[*g.skin].empty()) built[*g.skin] = bvh::build_triangle_bvh(scene.meshes[*g.skin]);
    return built;
}

PreparedHair prepare_hair(const Scene& scene, const PrepOptions& options,
                          const std::vector<bvh::Bvh>* skin_bvhs) {
    if (!scene.assets_loaded) throw std::logic_error("prepare_hair: load_scene_assets first");
    std::vector<bvh::Bvh> built;
    if (!skin_bvhs) {
        built = build_skin_bvhs(scene);
        skin_bvhs = &built;
    }
    std::vector<HairInput> inputs;
    for (std::size_t i = 0; i < scene.grooms.size(); ++i) {
        const GroomSpec& g = scene.grooms[i];
        HairInput in;
        in.groom = &scene.groom_data.at(i);
        in.seed = g.seed;
        in.fit_to_skin = g.fit_to_skin;
        if (g.skin) {
            in.skin = &scene.meshes.at(*g.skin);
            in.skin_bvh = &skin_bvhs->at(*g.skin);
        }
        const bool children = i < scene.child_data.size() && scene.child_data[i].strand_count() > 0;
        if (!children || g.children.keep_guides) inputs.push_back(in);
        if (children) {
            in.groom = &scene.child_data[i];
            in.seed = children_sample_seed(g.seed, g.children.seed);
            in.children = true;
            inputs.push_back(in);
        }
    }
    return prepare_hair(inputs, scene.occlusion, options);
}

} // namespace fg::scene
