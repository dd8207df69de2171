#include "cli/inspect_command.h"

#include "bvh/bvh_pack.h"
#include "bvh/bvh_stats.h"
#include "bvh/interior_ball.h"
#include "bvh/segment_bvh.h"
#include "bvh/triangle_bvh.h"
#include "prep/child_strands.h"
#include "scene/default_scene.h"
#include "scene/scene_json.h"
#include "prep/strand_prep.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <string>
#include <vector>

namespace fg::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Bounds {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};
    void add(glm::vec3 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
};

template <class Points> Bounds bounds_of(const Points& pts) {
    Bounds b;
    for (const glm::vec3& p : pts) b.add(p);
    return b;
}

void print_bounds(std::FILE* out, const Bounds& b) {
    const glm::vec3 size = b.hi - b.lo;
    std::fprintf(out, "    bounds [%.4g %.4g %.4g] .. [%.4g %.4g %.4g] (size %.4g x %.4g x %.4g)\n",
                 double(b.lo.x), double(b.lo.y), double(b.lo.z), double(b.hi.x), double(b.hi.y),
                 double(b.hi.z), double(size.x), double(size.y), double(size.z));
}

std::string mib(std::size_t bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return buf;
}

const char* kind_name(scene::GroomKind k) {
    switch (k) {
    case scene::GroomKind::Tfx: return "tfx";
    case scene::GroomKind::Hair: return "hair";
    case scene::GroomKind::Procedural: return "procedural";
    }
    return "?";
}

struct BufferLine {
    std::string name;
    std::size_t bytes;
    std::string layout;
};

} // namespace

int inspect_command(const std::optional<std::filesystem::path>& scene_path, std::FILE* out,
                    std::FILE* err) {
    auto t = Clock::now();
    scene::Scene s = scene_path ? scene::load_scene(*scene_path) : scene::default_scene();
    // One BVH per skin, timed here and reported below; the children's roots and the
    // preprocessing's closest skin points use them, as a render's do.
    std::vector<bvh::Bvh> skin_bvhs(s.meshes.size());
    std::vector<double> skin_build_s(s.meshes.size());
    const double scene_s = seconds_since(t);
    for (std::size_t i = 0; i < s.meshes.size(); ++i) {
        t = Clock::now();
        skin_bvhs[i] = bvh::build_triangle_bvh(s.meshes[i]);
        skin_build_s[i] = seconds_since(t);
    }
    t = Clock::now();
    scene::add_children(s, &skin_bvhs); // generated at load, as a render does
    const double load_s = scene_s + seconds_since(t);
    for (const std::string& w : s.warnings) std::fprintf(err, "warning: %s\n", w.c_str());

    std::fprintf(out, "scene %s (loaded in %.2f s)\n", s.source.c_str(), load_s);
    const scene::Camera& c = s.camera;
    std::fprintf(out, "camera: eye [%.4g %.4g %.4g], target [%.4g %.4g %.4g], fov %.4g deg, %ux%u, "
                      "frames %d-%d%s\n",
                 double(c.eye.x), double(c.eye.y), double(c.eye.z), double(c.target.x),
                 double(c.target.y), double(c.target.z), double(c.fov_degrees), c.resolution.x,
                 c.resolution.y, c.first_frame, c.last_frame,
                 c.motion == scene::CameraMotion::Keyframes ? " (keyframed)"
                 : c.motion == scene::CameraMotion::Orbit   ? " (orbit)"
                                                            : "");

    std::size_t triangles = 0, vertices = 0, strands = 0, points = 0;
    for (const auto& m : s.meshes) triangles += m.triangles.size(), vertices += m.positions.size();
    for (const auto& g : s.groom_data) strands += g.strand_count(), points += g.points.size();
    std::fprintf(out, "counts: %zu meshes, %zu vertices, %zu triangles, %zu grooms, %zu strands, "
                      "%zu points\n",
                 s.meshes.size(), vertices, triangles, s.groom_data.size(), strands, points);

    for (std::size_t i = 0; i < s.meshes.size(); ++i) {
        const scene::Mesh& m = s.meshes[i];
        std::fprintf(out, "  skin '%s' (%s): %zu vertices, %zu triangles, %zu dropped\n",
                     s.skins[i].name.c_str(),
                     s.skins[i].shape == scene::SkinShape::Obj ? s.skins[i].path.string().c_str()
                     : s.skins[i].shape == scene::SkinShape::Sphere ? "sphere"
                                                                    : "plane",
                     m.positions.size(), m.triangles.size(), m.dropped_triangles);
        const Bounds box = bounds_of(m.positions);
        print_bounds(out, box);
        // As the renderer will find it, for ray origins within a skin's size of it (the renderer
        // takes the hair's and skins' own box, so its margin differs in the last digits).
        const glm::dvec3 lo(box.lo), hi(box.hi);
        const auto ball = bvh::interior_ball(m, {0, uint32_t(m.triangles.size())}, lo - (hi - lo), hi + (hi - lo));
        if (ball)
            std::fprintf(out, "    closed: inner ball of radius %.4g about [%.4g %.4g %.4g] (rays into it are not traced)\n",
                         ball->w, ball->x, ball->y, ball->z);
        else
            std::fprintf(out, "    no inner ball (open, not star-shaped about its vertex mean, or degenerate)\n");
    }
    for (std::size_t i = 0; i < s.groom_data.size(); ++i) {
        const scene::Groom& g = s.groom_data[i];
        const scene::GroomSpec& spec = s.grooms[i];
        std::size_t min_pts = SIZE_MAX, max_pts = 0;
        for (std::size_t k = 0; k < g.strand_count(); ++k)
            min_pts = std::min(min_pts, g.point_count(k)), max_pts = std::max(max_pts, g.point_count(k));
        const auto [rmin, rmax] = std::minmax_element(g.radii.begin(), g.radii.end());
        std::fprintf(out, "  groom '%s' (%s%s%s) on %s: %zu strands, %zu points (%zu-%zu per strand), "
                          "radius %.3g-%.3g, %zu dropped\n",
                     spec.name.c_str(), kind_name(spec.kind), spec.path.empty() ? "" : " ",
                     spec.path.string().c_str(),
                     spec.skin ? ("'" + s.skins[*spec.skin].name + "'").c_str() : "no skin",
                     g.strand_count(), g.points.size(), min_pts, max_pts, double(*rmin),
                     double(*rmax), g.dropped_strands);
        if (!s.groom_drops[i].summary().empty())
            std::fprintf(out, "    dropped %s\n", s.groom_drops[i].summary().c_str());
        print_bounds(out, bounds_of(g.points));
        const scene::ChildParams& cp = spec.children;
        if (i < s.child_data.size() && cp.count > 0) {
            const scene::Groom& ch = s.child_data[i];
            const scene::ChildStats& cs = s.child_stats[i];
            std::fprintf(out, "    children: %u per guide (%s, radius %.3g), %zu strands, %zu points, "
                              "%zu dropped, generated in %.3f s (%.3f s CPU) on %u threads%s\n",
                         cp.count, cp.mode == scene::ChildMode::Simple ? "simple" : "interpolated",
                         double(cp.radius), ch.strand_count(), ch.points.size(), cs.dropped,
                         cs.seconds, cs.cpu_seconds, cs.threads, cp.keep_guides ? "" : "; the guides are not rendered");
        }
    }

    // The skin BVHs built above, and their buffers.
    std::vector<BufferLine> buffers;
    for (std::size_t i = 0; i < s.meshes.size(); ++i) {
        const bvh::BvhStats st = bvh::compute_stats(skin_bvhs[i]);
        std::fprintf(out, "skin BVH '%s': %s, built in %.3f s\n", s.skins[i].name.c_str(),
                     bvh::format_stats(st).c_str(), skin_build_s[i]);
        const std::string n = "skin '" + s.skins[i].name + "' ";
        buffers.push_back({n + "BVH nodes", bvh::packed_node_bytes(skin_bvhs[i]),
                           "32 B per inner node, on a 16-bit grid"});
        buffers.push_back({n + "triangles", std::max<std::size_t>(1, skin_bvhs[i].prims.size()) *
                                                sizeof(gpu::SkinTriangleGpu),
                           "48 B per triangle"});
        buffers.push_back({n + "shading normals (est.)",
                           s.meshes[i].positions.size() * 16 + s.meshes[i].triangles.size() * 16,
                           "16 B per vertex + 16 B per triangle"});
    }

    t = Clock::now();
    const scene::PreparedHair hair = scene::prepare_hair(s, {}, &skin_bvhs);
    const double prep_s = seconds_since(t);
    const auto& ps = hair.stats;
    std::fprintf(out, "strand preprocessing: %zu strands (%zu guides, %zu children), %zu -> %zu points "
                      "(%zu strands refined), %.2f s\n",
                 ps.strands, ps.guide_strands, ps.child_strands, ps.points_in, ps.points_out,
                 ps.refined_strands, prep_s);
    std::fprintf(out, "  layer thickness %.4g (%s), roots on skin %zu (distance mean %.3g, max %.3g), "
                      "fitted to the skin: %zu strands moved, %zu points lifted (%zu strands proved clear "
                      "of it without per-point queries)\n",
                 double(hair.layer_thickness), hair.thickness_derived ? "derived: p95 height" : "scene",
                 ps.roots_on_skin, ps.mean_root_distance, ps.max_root_distance, ps.roots_moved,
                 ps.points_lifted, ps.strands_cleared);
    if (!hair.lengths.empty()) {
        double sum = 0;
        for (float l : hair.lengths) sum += l;
        std::fprintf(out, "  strand length mean %.4g\n", sum / static_cast<double>(hair.lengths.size()));
    }

    if (ps.strands > 0) {
        t = Clock::now();
        const bvh::Bvh hair_bvh = bvh::build_segment_bvh(hair.hair);
        const double build_s = seconds_since(t);
        std::fprintf(out, "hair BVH (ray-traced occlusion only): %s, built in %.3f s\n",
                     bvh::format_stats(bvh::compute_stats(hair_bvh)).c_str(), build_s);
        buffers.push_back({"hair points", ps.points_out * 16, "RGBA32F P.xyz, radius"});
        buffers.push_back({"hair frames", ps.points_out * 16, "RGBA32F frame x.xyz, s"});
        buffers.push_back({"hair tangents", ps.points_out * 16, "RGBA32F tangent.xyz, h_O"});
        buffers.push_back({"point strand", ps.points_out * 4, "R32UI"});
        buffers.push_back({"strands", ps.strands * 16, "RGBA32UI first, count, seed"});
        buffers.push_back({"strand normals", ps.strands * 16, "RGBA32F N_O.xyz, length"});
        buffers.push_back({"hair BVH nodes (raytraced)", bvh::packed_node_bytes(hair_bvh),
                           "32 B per inner node, on a 16-bit grid"});
        buffers.push_back({"hair BVH segments (raytraced)",
                           hair_bvh.prims.size() * (sizeof(gpu::HairSegmentGpu) + sizeof(gpu::HairSegmentIdGpu)),
                           "32 B round cone + 8 B id"});
    }
    std::size_t total = 0;
    std::fprintf(out, "GPU memory, static buffers (estimate):\n");
    for (const BufferLine& b : buffers) {
        std::fprintf(out, "  %-40s %12s  (%s)\n", b.name.c_str(), mib(b.bytes).c_str(), b.layout.c_str());
        total += b.bytes;
    }
    std::fprintf(out, "  %-40s %12s\n", "total", mib(total).c_str());
    return 0;
}

} // namespace fg::cli
