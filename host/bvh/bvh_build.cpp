#include "bvh/bvh_build.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace fg::bvh {
namespace {

// Four floats of a box corner (w unused) grown with one SIMD min/max where SSE is there: the
// binning loop grows three bins per primitive, which dominates the build.
#if defined(__SSE__)
using V4 = __m128;
inline V4 load4(const float* p) { return _mm_load_ps(p); }
inline V4 min4(V4 a, V4 b) { return _mm_min_ps(a, b); }
inline V4 max4(V4 a, V4 b) { return _mm_max_ps(a, b); }
inline V4 splat4(float f) { return _mm_set1_ps(f); }
inline glm::vec3 xyz(V4 v) {
    alignas(16) float f[4];
    _mm_store_ps(f, v);
    return {f[0], f[1], f[2]};
}
#else
struct V4 {
    float v[4];
};
inline V4 load4(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline V4 min4(V4 a, V4 b) { return {{std::min(a.v[0], b.v[0]), std::min(a.v[1], b.v[1]), std::min(a.v[2], b.v[2]), 0.0f}}; }
inline V4 max4(V4 a, V4 b) { return {{std::max(a.v[0], b.v[0]), std::max(a.v[1], b.v[1]), std::max(a.v[2], b.v[2]), 0.0f}}; }
inline V4 splat4(float f) { return {{f, f, f, f}}; }
inline glm::vec3 xyz(V4 v) { return {v.v[0], v.v[1], v.v[2]}; }
#endif

struct Box4 {
    V4 lo = splat4(std::numeric_limits<float>::infinity());
    V4 hi = splat4(-std::numeric_limits<float>::infinity());
    Aabb aabb() const { return {xyz(lo), xyz(hi)}; }
};

// Subtrees at most this large are built independently (in parallel); the split decisions do
// not depend on it, only the node order does, and it is a constant so that order is fixed.
constexpr uint32_t kParallelSubtreeSize = 1u << 15;
constexpr uint32_t kMaxBins = 64;

struct alignas(16) Ref {
    float lo[4]; // box corners as 4 floats (w = 0) for load4
    float hi[4];
    glm::vec3 centroid;
    uint32_t id;
};

struct Task {
    uint32_t node; // index in the node vector being filled
    uint32_t begin, end;
    uint32_t depth;
    Aabb centroids;
};

// A subtree left for the parallel phase: its root is a placeholder node of the top tree.
struct Deferred {
    Task task;
    std::vector<Node> nodes; // the subtree, its root at [0]
};

// Bin scale of one axis: 0 where the centroids do not spread along it (or spread so little
// that the scale would overflow), so such an axis is never binned.
float bin_scale(float extent, uint32_t bins) {
    const float s = extent > 0.0f ? static_cast<float>(bins) * 0.99999f / extent : 0.0f;
    return std::isfinite(s) ? s : 0.0f;
}

// No default member initializers: the bin array lives on the stack of every split, and only
// the bins in use are reset.
struct Bin {
    V4 lo, hi;
    uint32_t count;
};

class Builder {
public:
    Builder(std::vector<Ref>& refs, const BuildOptions& o) : refs_(refs), o_(o) {
        o_.bins = std::clamp(o_.bins, 4u, kMaxBins);
        o_.max_leaf_size = leaf_size_limit(o_);
        // The fixed traversal stacks (GPU kBvhStackSize, host traverse.cpp) hold 64 levels.
        o_.max_depth = std::clamp(o_.max_depth, 16u, 64u);
    }

    // Builds the subtree of `root` into `nodes` (root already allocated, its box set). With a
    // non-null `deferred`, tasks of at most kParallelSubtreeSize primitives are handed out
    // instead of built.
    void build(std::vector<Node>& nodes, Task root, std::vector<Deferred>* deferred) const;

private:
    // The best SAH split of a task: axis (-1: none possible), the bin it splits before, and
    // its cost in the units of BuildOptions (node_cost + primitive_cost x area-weighted counts).
    struct Split {
        int axis = -1;
        uint32_t bin = 0;
        float cost = 0.0f;
    };
    Split find_split(const Task& t, float parent_area) const;
    uint32_t partition(const Task& t, const Split& s, Aabb& lbox, Aabb& rbox, Aabb& lc,
                       Aabb& rc) const;
    uint32_t median_split(const Task& t, Aabb& lbox, Aabb& rbox, Aabb& lc, Aabb& rc) const;

    std::vector<Ref>& refs_;
    BuildOptions o_;
};

Builder::Split Builder::find_split(const Task& t, float parent_area) const {
    Split best;
    best.cost = std::numeric_limits<float>::infinity();
    // Small nodes need no more bins than primitives (most nodes are small).
    const uint32_t nb = std::min(o_.bins, std::max(4u, t.end - t.begin));
    const glm::vec3 extent = t.centroids.extent();
    Bin bins[3][kMaxBins];
    glm::vec3 scale;
    for (int a = 0; a < 3; ++a) {
        scale[a] = bin_scale(extent[a], nb);
        for (uint32_t b = 0; b < nb; ++b) bins[a][b] = {Box4{}.lo, Box4{}.hi, 0};
    }
    const glm::vec3 lo = t.centroids.lo;
    for (uint32_t i = t.begin; i < t.end; ++i) {
        const Ref& r = refs_[i];
        const V4 rlo = load4(r.lo), rhi = load4(r.hi);
        for (int a = 0; a < 3; ++a) {
            const uint32_t b =
                std::min(static_cast<uint32_t>((r.centroid[a] - lo[a]) * scale[a]), nb - 1);
            Bin& bin = bins[a][b];
            bin.lo = min4(bin.lo, rlo);
            bin.hi = max4(bin.hi, rhi);
            ++bin.count;
        }
    }
    float right_area[kMaxBins];
    uint32_t right_count[kMaxBins];
    for (int a = 0; a < 3; ++a) {
        if (scale[a] == 0.0f) continue;
        Box4 acc;
        uint32_t count = 0;
        for (uint32_t b = nb - 1; b > 0; --b) {
            acc.lo = min4(acc.lo, bins[a][b].lo);
            acc.hi = max4(acc.hi, bins[a][b].hi);
            count += bins[a][b].count;
            right_area[b] = acc.aabb().half_area();
            right_count[b] = count;
        }
        acc = Box4{};
        count = 0;
        for (uint32_t b = 1; b < nb; ++b) { // split between bin b-1 and b
            acc.lo = min4(acc.lo, bins[a][b - 1].lo);
            acc.hi = max4(acc.hi, bins[a][b - 1].hi);
            count += bins[a][b - 1].count;
            if (count == 0 || right_count[b] == 0) continue;
            const float cost = acc.aabb().half_area() * static_cast<float>(count) +
                               right_area[b] * static_cast<float>(right_count[b]);
            if (cost < best.cost) best = {a, b, cost};
        }
    }
    if (best.axis >= 0)
        best.cost = o_.node_cost + o_.primitive_cost * best.cost / std::max(parent_area, 1e-30f);
    return best;
}

uint32_t Builder::partition(const Task& t, const Split& s, Aabb& lbox, Aabb& rbox, Aabb& lc,
                            Aabb& rc) const {
    const int a = s.axis;
    const float lo = t.centroids.lo[a];
    const uint32_t nb = std::min(o_.bins, std::max(4u, t.end - t.begin)); // as in find_split
    const float scale = bin_scale(t.centroids.extent()[a], nb);
    uint32_t i = t.begin, j = t.end;
    Box4 l, r;
    // Hoare-style: the same bin arithmetic as find_split, so both agree on every primitive.
    while (i < j) {
        const Ref& ref = refs_[i];
        const uint32_t b = std::min(static_cast<uint32_t>((ref.centroid[a] - lo) * scale), nb - 1);
        if (b < s.bin) {
            l.lo = min4(l.lo, load4(ref.lo));
            l.hi = max4(l.hi, load4(ref.hi));
            lc.grow(ref.centroid);
            ++i;
        } else {
            --j;
            std::swap(refs_[i], refs_[j]);
            r.lo = min4(r.lo, load4(refs_[j].lo));
            r.hi = max4(r.hi, load4(refs_[j].hi));
            rc.grow(refs_[j].centroid);
        }
    }
    lbox = l.aabb();
    rbox = r.aabb();
    return i;
}

uint32_t Builder::median_split(const Task& t, Aabb& lbox, Aabb& rbox, Aabb& lc, Aabb& rc) const {
    const glm::vec3 e = t.centroids.extent();
    const int a = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    const uint32_t mid = t.begin + (t.end - t.begin) / 2;
    std::nth_element(refs_.begin() + t.begin, refs_.begin() + mid, refs_.begin() + t.end,
                     [a](const Ref& x, const Ref& y) { return x.centroid[a] < y.centroid[a]; });
    for (uint32_t i = t.begin; i < t.end; ++i) {
        (i < mid ? lbox : rbox).grow(Aabb{glm::vec3(refs_[i].lo[0], refs_[i].lo[1], refs_[i].lo[2]),
                                          glm::vec3(refs_[i].hi[0], refs_[i].hi[1], refs_[i].hi[2])});
        (i < mid ? lc : rc).grow(refs_[i].centroid);
    }
    return mid;
}

void Builder::build(std::vector<Node>& nodes, Task root, std::vector<Deferred>* deferred) const {
    std::vector<Task> stack;
    stack.reserve(2 * o_.max_depth + 2);
    stack.push_back(root);
    while (!stack.empty()) {
        const Task t = stack.back();
        stack.pop_back();
        const uint32_t n = t.end - t.begin;
        if (deferred && n <= kParallelSubtreeSize && t.depth > 0) {
            deferred->push_back({t, {}});
            continue;
        }
        Node& node = nodes[t.node];
        const auto make_leaf = [&] {
            node.first = t.begin;
            node.count = n;
        };
        if (n == 1) {
            make_leaf();
            continue;
        }
        // Close to the depth bound, object-median splits finish within log2(n) more levels.
        const bool near_max_depth =
            t.depth + std::bit_width(n) + 1 >= o_.max_depth;
        const float area = node.box.half_area();
        Aabb lbox, rbox, lc, rc;
        uint32_t mid = t.begin;
        if (!near_max_depth && t.centroids.extent() != glm::vec3(0.0f)) {
            const Split s = find_split(t, area);
            const float leaf_cost = o_.primitive_cost * static_cast<float>(n);
            if (n <= o_.max_leaf_size && (s.axis < 0 || leaf_cost <= s.cost)) {
                make_leaf();
                continue;
            }
            if (s.axis >= 0) mid = partition(t, s, lbox, rbox, lc, rc);
        } else if (n <= o_.max_leaf_size) {
            make_leaf();
            continue;
        }
        if (mid == t.begin || mid == t.end) {
            // No usable SAH split (coincident centroids) or near the depth bound.
            lbox = rbox = lc = rc = Aabb{};
            mid = median_split(t, lbox, rbox, lc, rc);
        }
        const uint32_t children = static_cast<uint32_t>(nodes.size());
        node.first = children;
        node.count = 0;
        nodes.push_back({lbox, 0, 0}); // `node` may dangle from here on
        nodes.push_back({rbox, 0, 0});
        // Right pushed first: the left subtree is built (and laid out) first, depth-first.
        stack.push_back({children + 1, mid, t.end, t.depth + 1, rc});
        stack.push_back({children, t.begin, mid, t.depth + 1, lc});
    }
}

} // namespace

uint32_t leaf_size_limit(const BuildOptions& options) {
    return std::clamp(options.max_leaf_size, 1u, gpu::kBvhMaxLeafSize);
}

bool kept_primitive(const Aabb& b, const glm::vec3& c) {
    const bool finite = std::isfinite(b.lo.x) && std::isfinite(b.lo.y) && std::isfinite(b.lo.z) &&
                        std::isfinite(b.hi.x) && std::isfinite(b.hi.y) && std::isfinite(b.hi.z) &&
                        std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
    return finite && !b.empty();
}

Bvh build_bvh(std::span<const Aabb> bounds, std::span<const glm::vec3> centroids,
              const BuildOptions& options) {
    if (!centroids.empty() && centroids.size() != bounds.size())
        throw std::invalid_argument("build_bvh: bounds and centroids differ in size");
    if (bounds.size() >= (1ull << 31)) throw std::invalid_argument("build_bvh: too many primitives");
    std::vector<Ref> refs;
    refs.reserve(bounds.size());
    Aabb root_box, root_centroids;
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        const Aabb& b = bounds[i];
        const glm::vec3 c = centroids.empty() ? b.center() : centroids[i];
        if (!kept_primitive(b, c)) continue;
        refs.push_back({{b.lo.x, b.lo.y, b.lo.z, 0.0f}, {b.hi.x, b.hi.y, b.hi.z, 0.0f}, c, static_cast<uint32_t>(i)});
        root_box.grow(b);
        root_centroids.grow(c);
    }
    Bvh bvh;
    if (refs.empty()) return bvh;
    const uint32_t n = static_cast<uint32_t>(refs.size());
    Builder builder(refs, options);

    bvh.nodes.reserve(2 * static_cast<std::size_t>(n));
    bvh.nodes.push_back({root_box, 0, 0});
    std::vector<Deferred> deferred;
    builder.build(bvh.nodes, {0, 0, n, 0, root_centroids}, &deferred);

    // The subtrees, each into its own vector: on worker threads, taking the next by an atomic.
    uint32_t threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    threads = std::min<uint32_t>(threads, static_cast<uint32_t>(deferred.size()));
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next++; i < deferred.size(); i = next++) {
            Deferred& d = deferred[i];
            d.nodes.reserve(2 * static_cast<std::size_t>(d.task.end - d.task.begin));
            d.nodes.push_back(bvh.nodes[d.task.node]);
            Task local = d.task;
            local.node = 0;
            builder.build(d.nodes, local, nullptr);
        }
    };
    if (threads <= 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (uint32_t i = 1; i < threads; ++i) pool.emplace_back(work);
        work();
        for (auto& th : pool) th.join();
    }
    // Stitch: the subtree root replaces its placeholder, the rest is appended, child indices
    // shifted by where the subtree landed.
    for (Deferred& d : deferred) {
        const uint32_t shift = static_cast<uint32_t>(bvh.nodes.size()) - 1;
        for (Node& node : d.nodes)
            if (!node.leaf()) node.first += shift;
        bvh.nodes[d.task.node] = d.nodes[0];
        bvh.nodes.insert(bvh.nodes.end(), d.nodes.begin() + 1, d.nodes.end());
    }
    bvh.prims.resize(n);
    for (uint32_t i = 0; i < n; ++i) bvh.prims[i] = refs[i].id;
    return bvh;
}

} // namespace fg::bvh
