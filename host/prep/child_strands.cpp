#include "prep/child_strands.h"

#include "core/error.h"
#include "core/parallel_for.h"
#include "prep/strand_prep.h"
#include "prep/surface_frame.h"
#include "scene/render_limits.h"
#include "scene/scene_assets.h"

#include "bvh/bvh.h"
#include "bvh/closest_point.h"
#include "model/frame_ref.h"
#include "scene/catmull_rom.h"
#include "scene/groom_builder.h"
#include "scene/stable_math.h"
#include "scene/stable_random.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>
#include <span>
#include <thread>
#include <vector>

namespace fg::scene {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Random streams of one child (hash3(seed, child index, stream)).
enum Stream : uint64_t { kRadius = 1, kAngle, kLength, kThickness };

// A guide made smooth and dense: the Catmull-Rom curve through its points, sampled finely
// enough that linear interpolation between samples stays on it, with arc-length fractions.
struct GuideCurve {
    uint32_t first = 0, count = 0; // into the shared dense arrays
    glm::dvec3 skin_normal{0.0};   // at the root (the first tangent without a skin)
    glm::dvec3 skin_tangent{0.0};  // in the tangent plane, for the root disk
};

struct DenseGuides {
    std::vector<GuideCurve> curves;
    std::vector<glm::dvec3> points;
    std::vector<double> radii, arc;    // arc: fraction of the length, 0 at the root, 1 at the tip
    std::vector<glm::dvec3> fx, fy, ft; // rotation-minimizing frames (simple mode only)
};

glm::dvec3 skin_normal_at(const Mesh& skin, const bvh::SurfacePoint& sp) {
    const glm::dvec3 n = skin_direction_at(skin, sp);
    const double len = glm::length(n);
    return len > 0 ? n / len : glm::dvec3(0, 1, 0);
}

uint32_t child_points_of(std::size_t guide_points, const ChildParams& p) {
    return p.points ? p.points
                    : std::max<uint32_t>(static_cast<uint32_t>(guide_points), kDefaultChildPoints);
}

// Enough dense samples per guide segment that the child's points fall between samples a
// quarter of a child segment apart.
std::size_t dense_pieces(std::size_t guide_points, uint32_t child_points) {
    const std::size_t segments = guide_points - 1;
    return std::max<std::size_t>(2, (4 * (child_points - 1) + segments - 1) / segments);
}

DenseGuides densify(const Groom& g, const ChildParams& p, const Mesh* skin, const bvh::Bvh* bvh,
                    unsigned threads) {
    DenseGuides d;
    const std::size_t n = g.strand_count();
    d.curves.resize(n);
    uint32_t total = 0;
    for (std::size_t s = 0; s < n; ++s) {
        const std::size_t pts = g.point_count(s);
        d.curves[s].first = total;
        d.curves[s].count = static_cast<uint32_t>((pts - 1) * dense_pieces(pts, child_points_of(pts, p)) + 1);
        total += d.curves[s].count;
    }
    d.points.resize(total);
    d.radii.resize(total);
    d.arc.resize(total);
    const bool frames = p.mode == ChildMode::Simple;
    if (frames) d.fx.resize(total), d.fy.resize(total), d.ft.resize(total);
    parallel_for(n, [&](std::size_t s) {
        const uint32_t a = g.strand_offsets[s], b = g.strand_offsets[s + 1];
        std::vector<glm::vec3> rp;
        std::vector<float> rr;
        catmull_rom_refine(std::span(g.points.data() + a, b - a), std::span(g.radii.data() + a, b - a),
                           dense_pieces(b - a, child_points_of(b - a, p)), rp, rr);
        GuideCurve& c = d.curves[s];
        double length = 0;
        for (uint32_t i = 0; i < c.count; ++i) {
            d.points[c.first + i] = rp[i];
            d.radii[c.first + i] = rr[i];
            if (i > 0) length += glm::length(glm::dvec3(rp[i]) - glm::dvec3(rp[i - 1]));
            d.arc[c.first + i] = length;
        }
        for (uint32_t i = 0; i < c.count; ++i)
            d.arc[c.first + i] = length > 0 ? d.arc[c.first + i] / length
                                            : static_cast<double>(i) / (c.count - 1);
        d.arc[c.first + c.count - 1] = 1.0;
        const glm::dvec3 root = d.points[c.first];
        glm::dvec3 t0 = d.points[c.first + c.count - 1] - root;
        for (uint32_t i = 1; i < c.count; ++i)
            if (d.points[c.first + i] != root) { t0 = d.points[c.first + i] - root; break; }
        t0 = glm::length(t0) > 0 ? glm::normalize(t0) : glm::dvec3(0, 1, 0);
        c.skin_normal = t0;
        if (skin && bvh) c.skin_normal = skin_normal_at(*skin, bvh::closest_point(*bvh, *skin, rp[0]));
        // The disk's first axis: the guide's direction in the tangent plane (any if upright).
        glm::dvec3 e = t0 - glm::dot(t0, c.skin_normal) * c.skin_normal;
        c.skin_tangent = glm::length(e) > 1e-6 ? glm::normalize(e) : any_perpendicular(c.skin_normal);
        if (frames) {
            const std::vector<model::Frame> f = model::rotation_minimizing_frames(
                std::span(d.points.data() + c.first, c.count), c.skin_tangent);
            for (uint32_t i = 0; i < c.count; ++i)
                d.fx[c.first + i] = f[i].x, d.fy[c.first + i] = f[i].y, d.ft[c.first + i] = f[i].t;
        }
    }, threads);
    return d;
}

// The dense curve of guide `c` at arc fraction f: index of the segment start and its weight.
struct CurveAt {
    uint32_t i;
    double w;
};
CurveAt curve_at(const DenseGuides& d, const GuideCurve& c, double f) {
    const double* arc = d.arc.data() + c.first;
    const uint32_t hi = static_cast<uint32_t>(std::upper_bound(arc, arc + c.count, f) - arc);
    const uint32_t i = std::min(c.count - 2, hi == 0 ? 0u : hi - 1);
    const double span = arc[i + 1] - arc[i];
    const double w = span > 0 ? std::clamp((f - arc[i]) / span, 0.0, 1.0) : 0.0;
    return {c.first + i, w};
}
template <class T> T lerp_at(const std::vector<T>& v, CurveAt a) {
    return v[a.i] + a.w * (v[a.i + 1] - v[a.i]);
}

// Guide roots in a uniform grid for the nearest-guides queries of interpolated children.
class RootGrid {
public:
    explicit RootGrid(const DenseGuides& d) : d_(d) {
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
        for (const GuideCurve& c : d.curves) lo = glm::min(lo, root(c)), hi = glm::max(hi, root(c));
        const glm::dvec3 ext = glm::max(hi - lo, glm::dvec3(1e-30));
        // Roots lie on a surface: about sqrt(n) cells along the longest axis keeps a few per
        // occupied cell.
        const double longest = std::max({ext.x, ext.y, ext.z});
        cell_ = longest / std::clamp(std::sqrt(static_cast<double>(d.curves.size())), 1.0, 256.0);
        lo_ = lo;
        for (int k = 0; k < 3; ++k) dims_[k] = std::max(1, static_cast<int>(std::ceil(ext[k] / cell_)) + 1);
        start_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
        for (const GuideCurve& c : d.curves) ++start_[index(cell_of(root(c))) + 1];
        for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
        items_.resize(d.curves.size());
        roots_.resize(d.curves.size());
        std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
        for (uint32_t g = 0; g < d.curves.size(); ++g) {
            const uint32_t at = fill[index(cell_of(root(d.curves[g])))]++;
            items_[at] = g;
            roots_[at] = root(d.curves[g]); // beside its cell's others: no cache miss per guide
        }
    }

    // The k + 1 guides nearest p (fewer when the groom has fewer), nearest first, ties by index.
    void nearest(const glm::dvec3& p, uint32_t k, std::vector<std::pair<double, uint32_t>>& out) const {
        out.clear();
        const std::size_t want = std::min<std::size_t>(k + 1, d_.curves.size());
        const glm::ivec3 c = cell_of(p);
        const int max_ring = std::max({dims_[0], dims_[1], dims_[2]});
        for (int r = 0; r <= max_ring; ++r) {
            // The shell of cells at Chebyshev distance r: whole x rows (contiguous in the grid)
            // on its z and y faces, the two x faces elsewhere.
            for (int z = std::max(0, c.z - r); z <= std::min(dims_[2] - 1, c.z + r); ++z)
                for (int y = std::max(0, c.y - r); y <= std::min(dims_[1] - 1, c.y + r); ++y) {
                    const bool side = std::abs(z - c.z) == r || std::abs(y - c.y) == r;
                    const int step = side || r == 0 ? 1 : 2 * r;
                    for (int x = c.x - r; x <= c.x + r; x += step) {
                        if (x < 0 || x >= dims_[0]) continue;
                        const std::size_t cell = index({x, y, z});
                        for (uint32_t i = start_[cell]; i < start_[cell + 1]; ++i) {
                            const glm::dvec3 v = roots_[i] - p;
                            out.emplace_back(glm::dot(v, v), items_[i]);
                        }
                    }
                }
            // Every guide within r cells of p's cell is in: the ring's inner distance bounds the rest.
            if (out.size() >= want) {
                std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(want), out.end());
                const double reach = r * cell_;
                if (out[want - 1].first <= reach * reach) break;
            }
        }
        std::partial_sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(want), out.end());
        out.resize(want);
        for (auto& e : out) e.first = std::sqrt(e.first);
    }

private:
    glm::dvec3 root(const GuideCurve& c) const { return d_.points[c.first]; }
    glm::ivec3 cell_of(const glm::dvec3& p) const {
        glm::ivec3 c;
        for (int k = 0; k < 3; ++k)
            c[k] = std::clamp(static_cast<int>(std::floor((p[k] - lo_[k]) / cell_)), 0, dims_[k] - 1);
        return c;
    }
    std::size_t index(glm::ivec3 c) const {
        return (static_cast<std::size_t>(c.z) * dims_[1] + c.y) * dims_[0] + c.x;
    }

    const DenseGuides& d_;
    glm::dvec3 lo_{0.0};
    double cell_ = 1;
    int dims_[3] = {1, 1, 1};
    std::vector<uint32_t> start_, items_;
    std::vector<glm::dvec3> roots_; // of items_
};

} // namespace

uint64_t child_point_count(const Groom& guides, const ChildParams& p) {
    uint64_t total = 0;
    for (std::size_t s = 0; s < guides.strand_count(); ++s)
        total += uint64_t(p.count) * child_points_of(guides.point_count(s), p);
    return total;
}

Groom generate_children(const Groom& guides, const ChildParams& p, const Mesh* skin,
                        const bvh::Bvh* skin_bvh, unsigned threads, ChildStats* stats,
                        std::vector<uint32_t>* guides_of_child) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    if (skin && !skin_bvh) throw std::invalid_argument("generate_children: a skin needs its BVH");
    const bool on_skin = skin && skin_bvh && !skin->triangles.empty();
    const std::size_t n_guides = guides.strand_count();
    const std::size_t n_children = n_guides * p.count;

    // Every child's points in a slot of its own: the layout is fixed before any thread runs.
    std::vector<uint64_t> slot(n_guides + 1, 0);
    for (std::size_t g = 0; g < n_guides; ++g)
        slot[g + 1] = slot[g] + uint64_t(p.count) * child_points_of(guides.point_count(g), p);
    std::vector<glm::vec3> points(slot[n_guides]);
    std::vector<float> radii(slot[n_guides]);
    std::vector<uint32_t> used;
    if (guides_of_child) used.assign(n_children * p.guides, kNoGuide);

    if (n_children > 0) {
        const DenseGuides d = densify(guides, p, on_skin ? skin : nullptr, skin_bvh, threads);
        const std::optional<RootGrid> grid =
            p.mode == ChildMode::Interpolated ? std::optional<RootGrid>(std::in_place, d) : std::nullopt;
        const double clump = p.clump, clump_shape = p.clump_shape;
        parallel_for(n_children, [&](std::size_t child) {
            const std::size_t g = child / p.count, k = child % p.count;
            const GuideCurve& own = d.curves[g];
            const uint32_t np = child_points_of(guides.point_count(g), p);
            const uint64_t base = slot[g] + k * np;
            auto rnd = [&](Stream s) { return unit_double(hash3(p.seed, child, s)); };

            // Root: uniform in the disk of `radius` on the tangent plane at the guide's root.
            const double r = p.radius * std::sqrt(rnd(kRadius));
            const SinCos a = stable_sincos(kTwoPi * rnd(kAngle));
            const glm::dvec3 e1 = own.skin_tangent, e2 = glm::cross(own.skin_normal, own.skin_tangent);
            const glm::dvec3 offset = r * (a.cos * e1 + a.sin * e2);
            const glm::dvec3 guide_root = d.points[own.first];
            glm::dvec3 root = guide_root + offset;
            if (on_skin) root = glm::dvec3(bvh::closest_point(*skin_bvh, *skin, glm::vec3(root)).position);
            const double length = 1.0 - p.length_variation * rnd(kLength);
            const double thick = p.thickness * (1.0 - p.thickness_variation * rnd(kThickness));

            std::array<std::pair<double, uint32_t>, kMaxChildGuides> blend{};
            std::size_t n_blend = 0;
            if (grid) {
                thread_local std::vector<std::pair<double, uint32_t>> near;
                grid->nearest(root, p.guides, near);
                // Weights fall to 0 at the first guide left out, so a child's shape changes
                // continuously as its root moves across the skin.
                const double far = near.size() > p.guides ? near[p.guides].first : near.back().first * 1.0001;
                double sum = 0;
                for (std::size_t i = 0; i < std::min<std::size_t>(p.guides, near.size()); ++i) {
                    const double u = std::max(0.0, 1.0 - near[i].first / far);
                    const double w = far > 0 ? u * u : 1.0;
                    blend[n_blend++] = {w, near[i].second};
                    sum += w;
                }
                for (std::size_t i = 0; i < n_blend; ++i)
                    blend[i].first = sum > 0 ? blend[i].first / sum : 1.0 / double(n_blend);
            }
            if (!used.empty()) {
                if (!grid) used[child * p.guides] = static_cast<uint32_t>(g);
                for (std::size_t i = 0; i < n_blend; ++i)
                    if (blend[i].first > 0) used[child * p.guides + i] = blend[i].second;
            }
            // Simple: the offset in the root frame's coordinates, carried along the guide.
            glm::dvec3 local(0.0);
            if (!grid)
                local = {glm::dot(offset, d.fx[own.first]), glm::dot(offset, d.fy[own.first]),
                         glm::dot(offset, d.ft[own.first])};
            const glm::dvec3 shift = root - (guide_root + offset); // onto the skin
            for (uint32_t i = 0; i < np; ++i) {
                const double s = static_cast<double>(i) / (np - 1);
                const double f = s * length;
                const CurveAt at = curve_at(d, own, f);
                const glm::dvec3 on_guide = lerp_at(d.points, at);
                glm::dvec3 q;
                double rad;
                if (grid) {
                    q = root;
                    rad = 0;
                    for (std::size_t b = 0; b < n_blend; ++b) {
                        const GuideCurve& c = d.curves[blend[b].second];
                        const CurveAt ca = curve_at(d, c, f);
                        q += blend[b].first * (lerp_at(d.points, ca) - d.points[c.first]);
                        rad += blend[b].first * lerp_at(d.radii, ca);
                    }
                } else {
                    const glm::dvec3 carried = local.x * lerp_at(d.fx, at) + local.y * lerp_at(d.fy, at) +
                                               local.z * lerp_at(d.ft, at);
                    q = on_guide + (1.0 + p.tip_spread * s) * carried + shift;
                    rad = lerp_at(d.radii, at);
                }
                const double c = clump > 0 && i > 0
                                     ? clump * (clump_shape == 1.0 ? s : std::pow(s, clump_shape))
                                     : 0.0;
                q += c * (on_guide - q);
                points[base + i] = glm::vec3(q);
                radii[base + i] = static_cast<float>(rad * thick);
            }
        }, threads);
    }

    // Into a groom through the shared checks (a child of a guide a few ulps long may collapse).
    GroomBuilder builder(guides.source + " children");
    builder.reserve(n_children, points.size());
    for (std::size_t g = 0; g < n_guides; ++g) {
        const uint32_t np = child_points_of(guides.point_count(g), p);
        for (uint32_t k = 0; k < p.count; ++k) {
            const uint64_t base = slot[g] + uint64_t(k) * np;
            builder.add_strand(std::span(points.data() + base, np), std::span(radii.data() + base, np));
        }
    }
    if (guides_of_child) *guides_of_child = std::move(used);
    ChildStats st;
    st.dropped = builder.drops().total();
    st.children = builder.strand_count();
    st.threads = threads;
    Groom out;
    if (builder.strand_count() > 0) out = builder.finish();
    else out.source = guides.source + " children", out.strand_offsets.push_back(0);
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    st.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (stats) *stats = st;
    return out;
}

namespace {

// The hair the scene prepares (guides refined as strand_prep does, children as generated),
// against the renderer's limits (render_limits.h), before any child is generated: a refusal
// names the children block that asked for too much and the largest count that fits.
void check_hair_budget(const Scene& scene) {
    const uint32_t min_points = PrepOptions{}.min_points;
    uint64_t strands = 0, points = 0;
    std::optional<std::size_t> last_children;
    std::vector<uint64_t> per_child(scene.grooms.size(), 0); // points one child per guide adds
    for (std::size_t i = 0; i < scene.grooms.size(); ++i) {
        const Groom& g = scene.groom_data[i];
        const ChildParams& c = scene.grooms[i].children;
        if (c.count == 0 || c.keep_guides) {
            strands += g.strand_count();
            for (std::size_t s = 0; s < g.strand_count(); ++s)
                points += refined_point_count(g.point_count(s), min_points);
        }
        if (c.count > 0) {
            ChildParams one = c;
            one.count = 1;
            per_child[i] = child_point_count(g, one);
            strands += uint64_t(c.count) * g.strand_count();
            points += uint64_t(c.count) * per_child[i];
            last_children = i;
        }
    }
    if (points <= kMaxHairPoints && strands <= kMaxHairStrands) return;
    const uint64_t bytes = points * kHairDeviceBytesPerPoint + strands * kHairDeviceBytesPerStrand;
    std::string msg = "the hair would be " + with_commas(strands) + " strands of " + with_commas(points) +
                      " points (about " + std::to_string(bytes >> 20) +
                      " MiB of device buffers), more than the renderer's limit of " +
                      with_commas(kMaxHairPoints) + " points and " + with_commas(kMaxHairStrands) +
                      " strands (8 bytes per point in one storage buffer within 128 MiB, "
                      "lavapipe's maxStorageBufferRange)";
    if (!last_children) throw InputError(scene.source + ": " + msg);
    const std::size_t i = *last_children;
    const Groom& g = scene.groom_data[i];
    const uint64_t count = scene.grooms[i].children.count;
    const uint64_t other_points = points - count * per_child[i];
    const uint64_t other_strands = strands - count * g.strand_count();
    uint64_t fit = 0;
    if (other_points <= kMaxHairPoints && other_strands <= kMaxHairStrands)
        fit = std::min((kMaxHairPoints - other_points) / std::max<uint64_t>(1, per_child[i]),
                       (kMaxHairStrands - other_strands) / std::max<uint64_t>(1, g.strand_count()));
    throw InputError(scene.source + ": grooms[" + std::to_string(i) + "].children.count: " +
                     std::to_string(count) + " children per guide of " +
                     with_commas(g.strand_count()) + " guides: " + msg + "; at most " +
                     std::to_string(fit) + " children per guide fit");
}

void generate_all_children(Scene& scene, const std::vector<bvh::Bvh>* given) {
    scene.child_data.assign(scene.grooms.size(), Groom{});
    scene.child_stats.assign(scene.grooms.size(), ChildStats{});
    std::vector<bvh::Bvh> built;
    const bool any = std::any_of(scene.grooms.begin(), scene.grooms.end(),
                                 [](const GroomSpec& g) { return g.children.count > 0 && g.skin; });
    if (!given && any) {
        built = build_skin_bvhs(scene);
        given = &built;
    }
    for (std::size_t i = 0; i < scene.grooms.size(); ++i) {
        const GroomSpec& spec = scene.grooms[i];
        Groom& out = scene.child_data[i];
        out.strand_offsets.assign(1, 0);
        if (spec.children.count == 0) continue;
        const Mesh* skin = spec.skin ? &scene.meshes[*spec.skin] : nullptr;
        const bvh::Bvh* skin_bvh = skin ? &given->at(*spec.skin) : nullptr;
        out = generate_children(scene.groom_data[i], spec.children, skin, skin_bvh, 0, &scene.child_stats[i]);
        out.source = spec.name + " children";
        if (scene.child_stats[i].dropped > 0)
            scene.warnings.push_back(spec.name + ": dropped " + std::to_string(scene.child_stats[i].dropped) +
                                     " children (their guide is too short to give two distinct points)");
    }
}

} // namespace

void add_children(Scene& scene, const std::vector<bvh::Bvh>* skin_bvhs) {
    if (!scene.assets_loaded) throw std::logic_error("add_children: load_scene_assets first");
    check_hair_budget(scene);
    generate_all_children(scene, skin_bvhs);
}

} // namespace fg::scene
