// Strand points under their skin, with the grooms' fit_to_skin off and on (docs/benchmarks.md,
// "Strands on their skin"): every `step`-th prepared strand's points, each tested for
//  - inside the body: an odd number of skin crossings along N_O from the gather's ray origin;
//  - every skin ray blocked: 16 directions uniform in N_O's hemisphere, all hitting the skin.
// usage: furgather_bench_skin_fit SCENE.json [--children] [--step N]
// (guides only unless --children; step 4 for guides, 28 with children by default).
#include "bvh/ray_offset.h"
#include "bvh/traverse.h"
#include "bvh/triangle_bvh.h"
#include "prep/child_strands.h"
#include "prep/strand_prep.h"
#include "scene/scene_assets.h"
#include "scene/scene_json.h"
#include "scene/stable_random.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {

using namespace fg;

int crossings(const bvh::Bvh& b, const scene::Mesh& m, glm::vec3 o, glm::vec3 d) {
    int n = 0;
    for (int k = 0; k < 100; ++k) {
        const bvh::TriangleHit h = bvh::closest_hit(b, m, bvh::Ray{o, d});
        if (!h.hit()) break;
        ++n;
        o = bvh::offset_ray_origin(o + d * h.t, d);
    }
    return n;
}

glm::vec3 hemisphere_direction(glm::vec3 n, uint64_t point, uint64_t ray) {
    for (uint64_t k = 0;; ++k) { // rejection from the cube: uniform on the sphere
        const glm::dvec3 d(2 * scene::unit_double(scene::hash3(point, ray, 3 * k)) - 1,
                           2 * scene::unit_double(scene::hash3(point, ray, 3 * k + 1)) - 1,
                           2 * scene::unit_double(scene::hash3(point, ray, 3 * k + 2)) - 1);
        const double l2 = glm::dot(d, d);
        if (l2 > 1 || l2 < 1e-4) continue;
        const glm::vec3 u(d / std::sqrt(l2));
        return glm::dot(u, n) < 0 ? -u : u;
    }
}

void measure(const char* path, bool children, std::size_t step, bool fit) {
    scene::Scene s = scene::load_scene_description(path);
    for (scene::GroomSpec& g : s.grooms) {
        g.fit_to_skin = fit;
        if (!children) g.children.count = 0;
    }
    scene::load_scene_assets(s);
    if (children) scene::add_children(s);
    std::vector<bvh::Bvh> bvhs;
    for (const scene::Mesh& m : s.meshes) bvhs.push_back(bvh::build_triangle_bvh(m));
    const scene::PreparedHair h = scene::prepare_hair(s, {}, &bvhs);
    std::size_t points = 0, inside = 0, blocked = 0, blocked_inside = 0;
    for (std::size_t st = 0; st < h.hair.strand_count(); st += step) {
        const glm::vec3 n = h.occlusion_normals[st];
        for (uint32_t i = h.hair.strand_offsets[st]; i < h.hair.strand_offsets[st + 1]; ++i) {
            const glm::vec3 o = bvh::offset_ray_origin(h.hair.points[i], n);
            bool in = false;
            int hits = 0;
            for (std::size_t k = 0; k < s.meshes.size(); ++k) {
                in = in || crossings(bvhs[k], s.meshes[k], o, n) % 2 == 1;
            }
            for (uint64_t r = 0; r < 16; ++r) {
                const glm::vec3 d = hemisphere_direction(n, i, r);
                bool any = false;
                for (std::size_t k = 0; k < s.meshes.size() && !any; ++k)
                    any = bvh::any_hit(bvhs[k], s.meshes[k], bvh::Ray{o, d});
                hits += any;
            }
            ++points;
            inside += in;
            if (hits == 16) ++blocked, blocked_inside += in;
        }
    }
    std::printf("%s, %s, fit_to_skin %s: %zu strands moved, %zu points lifted; of %zu points sampled "
                "(every %zu-th strand): inside the body %zu (%.2f%%), every skin ray blocked %zu "
                "(%.2f%%; %zu of them inside)\n",
                path, children ? "with children" : "guides only", fit ? "on" : "off",
                h.stats.roots_moved, h.stats.points_lifted, points, step, inside,
                100.0 * double(inside) / double(points), blocked, 100.0 * double(blocked) / double(points),
                blocked_inside);
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: furgather_bench_skin_fit SCENE.json [--children] [--step N]\n");
        return 2;
    }
    bool children = false;
    std::size_t step = 0;
    for (int i = 2; i < argc; ++i) {
        if (std::strcmp(argv[i], "--children") == 0) children = true;
        else if (std::strcmp(argv[i], "--step") == 0 && i + 1 < argc) step = std::stoul(argv[++i]);
        else {
            std::fprintf(stderr, "furgather_bench_skin_fit: unknown argument '%s'\n", argv[i]);
            return 2;
        }
    }
    if (step == 0) step = children ? 28 : 4;
    try {
        measure(argv[1], children, step, false);
        measure(argv[1], children, step, true);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "furgather_bench_skin_fit: %s\n", e.what());
        return 2;
    }
    return 0;
}
