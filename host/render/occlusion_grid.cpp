#include "render/occlusion_grid.h"

#include "bvh/ray.h"
#include "core/finite.h"
#include "core/parallel_for.h"
#include "render/occlusion_density.h"
#include "render_layout.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <thread>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace fg::render {
namespace {

constexpr uint32_t kSide = gpu::kLayerBrickSide, kBrickVoxels = kSide * kSide * kSide;


struct Box {
    glm::vec3 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};
    bool valid() const { return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z; }
};

Box hair_box(const HairArrays& hair) {
    Box b;
    for (const glm::vec4& p : hair.points)
        if (finite(glm::vec3(p))) { b.lo = glm::min(b.lo, glm::vec3(p)); b.hi = glm::max(b.hi, glm::vec3(p)); }
    return b;
}

// A trilinear splat at q (voxel units): its low corner voxel i0 and q's place past it.
struct Splat {
    glm::ivec3 i0;
    glm::vec3 fr;
};
Splat splat_at(const glm::vec3& q) {
    const glm::vec3 c = q - 0.5f;
    const glm::ivec3 i0 = glm::ivec3(glm::floor(c));
    return {i0, c - glm::vec3(i0)};
}
// Corner j = (dz * 2 + dy) * 2 + dx of the 8 voxels a splat touches, and its weight.
glm::ivec3 corner(const Splat& s, int j) { return s.i0 + glm::ivec3(j & 1, (j >> 1) & 1, j >> 2); }
float corner_weight(const Splat& s, int j) {
    const int dx = j & 1, dy = (j >> 1) & 1, dz = j >> 2;
    return (dx ? s.fr.x : 1.0f - s.fr.x) * (dy ? s.fr.y : 1.0f - s.fr.y) * (dz ? s.fr.z : 1.0f - s.fr.z);
}

// A grid's box and voxel addressing, for the bake and the march alike.
struct Layout {
    glm::vec3 origin;
    float voxel;
    glm::uvec3 voxels; // a multiple of kSide per axis
    glm::uvec3 bricks() const { return voxels / kSide; }
    bool inside(const glm::ivec3& c) const {
        return c.x >= 0 && c.y >= 0 && c.z >= 0 && uint32_t(c.x) < voxels.x && uint32_t(c.y) < voxels.y &&
               uint32_t(c.z) < voxels.z;
    }
    std::size_t brick_of(const glm::ivec3& c) const {
        const glm::uvec3 b = glm::uvec3(c) / kSide, n = bricks();
        return (std::size_t(b.z) * n.y + b.y) * n.x + b.x;
    }
    // Voxel c in the box, in brick row `row` (z in bricks).
    bool in_row(const glm::ivec3& c, uint32_t row) const {
        return inside(c) && float(c.z) >= float(row * kSide) && float(c.z) < float((row + 1) * kSide);
    }
    uint32_t in_brick(const glm::ivec3& c) const {
        const glm::uvec3 l = glm::uvec3(c) % kSide;
        return (l.z * kSide + l.y) * kSide + l.x;
    }
};

// Calls f(c) for the low corner c (voxel units) of each voxel holding fur: a texel with a
// non-zero M (an all-zero texel adds zero depth).
template <class F> void for_each_fur_voxel(const OcclusionGrid& grid, F&& f) {
    const glm::uvec3 n = grid.voxels / kSide;
    for (uint32_t z = 0; z < n.z; ++z)
        for (uint32_t y = 0; y < n.y; ++y)
            for (uint32_t x = 0; x < n.x; ++x) {
                const uint32_t brick = grid.brick_index[(std::size_t(z) * n.y + y) * n.x + x];
                if (brick == 0) continue;
                for (uint32_t v = 0; v < kBrickVoxels; ++v) {
                    const glm::uvec4 t = grid.texels[std::size_t(brick - 1) * kBrickVoxels + v];
                    if (t.x == 0 && t.y == 0 && t.z == 0) continue;
                    f(glm::dvec3(glm::uvec3(x, y, z) * kSide +
                                 glm::uvec3(v % kSide, v / kSide % kSide, v / (kSide * kSide))));
                }
            }
}

// The ball about the box of the voxels holding fur that holds each of them whole (voxel units),
// its radius rounded up to a float; without fur, no ball (an infinite radius).
glm::vec4 fur_ball(const OcclusionGrid& grid) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for_each_fur_voxel(grid, [&](const glm::dvec3& c) { lo = glm::min(lo, c), hi = glm::max(hi, c + 1.0); });
    if (!(lo.x <= hi.x)) return glm::vec4(0.0f, 0.0f, 0.0f, std::numeric_limits<float>::infinity());
    // The centre is a multiple of half a voxel: a float holds it exactly, as the GPU will.
    const glm::dvec3 centre = glm::dvec3(glm::vec3(0.5 * (lo + hi)));
    double r2 = 0;
    for_each_fur_voxel(grid, [&](const glm::dvec3& c) {
        const glm::dvec3 far = glm::max(glm::abs(c - centre), glm::abs(c + 1.0 - centre));
        r2 = std::max(r2, glm::dot(far, far));
    });
    const float r = float(std::sqrt(r2));
    return glm::vec4(glm::vec3(centre), double(r) < std::sqrt(r2) ? std::nextafter(r, 1e30f) : r);
}

// The box around the hair with a voxel of margin, in whole bricks.
Layout layout_for(const Box& box, float voxel) {
    const glm::vec3 extent = (box.hi - box.lo) / voxel + 2.0f;
    const glm::uvec3 bricks(glm::max(glm::ceil(extent / float(kSide)), glm::vec3(1.0f)));
    return {box.lo - glm::vec3(voxel), voxel, bricks * kSide};
}

// The splats of every strand that may reach brick row `row` of g (z in bricks), in strand
// order: f(splat, l d, the segment's seven parts of L and S per unit l d), the corners left to
// f (in_row). Points
// at most v / 4 apart along every segment, each carrying its share of the segment's length times
// mean diameter, splatted trilinearly. Each voxel's splats come in the same order however the
// rows are split, so a split over threads gives the same sums to the bit. strand_z: each strand's
// points' z range (scene units), to pass over the strands (and segments) that cannot reach the
// rows. stop(): checked per strand, true to give up.
template <class F, class Stop>
void splat_row(const HairArrays& hair, const Layout& g, const std::vector<glm::vec2>& strand_z, uint32_t row,
               F&& f, Stop&& stop) {
    const float lo = float(row * kSide), hi = float((row + 1) * kSide), spacing = 0.25f * g.voxel;
    auto misses = [&](float za, float zb) { // in voxels; a splat reaches half a voxel past its point
        return std::max(za, zb) < lo - 1.0f || std::min(za, zb) >= hi + 1.0f;
    };
    for (std::size_t s = 0; s < hair.strand_count(); ++s) {
        const glm::vec2 z = (strand_z[s] - g.origin.z) / g.voxel;
        if (z.y < lo - 1.0f || z.x >= hi + 1.0f) continue; // (inf, -inf) for no finite point: passed over
        if (stop()) return;
        const uint32_t first = hair.strands[s].x, count = hair.strands[s].y;
        for (uint32_t i = first; i + 1 < first + count; ++i) {
            const glm::vec3 a(hair.points[i]), b(hair.points[i + 1]);
            if (misses((a.z - g.origin.z) / g.voxel, (b.z - g.origin.z) / g.voxel)) continue;
            const float l = glm::length(b - a);
            const float ld = l * (hair.points[i].w + hair.points[i + 1].w);
            if (!(l > 0.0f) || !(ld > 0.0f) || !std::isfinite(ld) || !finite(a) || !finite(b)) continue;
            const glm::vec3 t = (b - a) / l;
            const float parts[8] = {1.0f, 1.0f - t.x * t.x, 1.0f - t.y * t.y, 1.0f - t.z * t.z,
                                    -t.x * t.y, -t.x * t.z, -t.y * t.z, 0.0f};
            const uint32_t pieces = std::max(1u, uint32_t(std::ceil(std::min(l / spacing, 1e6f))));
            const float piece_ld = ld / float(pieces);
            for (uint32_t k = 0; k < pieces; ++k) {
                const glm::vec3 p = glm::mix(a, b, (float(k) + 0.5f) / float(pieces));
                f(splat_at((p - g.origin) / g.voxel), piece_ld, parts);
            }
        }
    }
}

// Each strand's points' z range, scene units.
std::vector<glm::vec2> strand_z_ranges(const HairArrays& hair) {
    std::vector<glm::vec2> z(hair.strand_count(), glm::vec2(std::numeric_limits<float>::infinity(),
                                                            -std::numeric_limits<float>::infinity()));
    for (std::size_t s = 0; s < z.size(); ++s)
        for (uint32_t i = hair.strands[s].x; i < hair.strands[s].x + hair.strands[s].y; ++i) {
            const float q = hair.points[i].z;
            if (std::isfinite(q)) z[s] = glm::vec2(std::min(z[s].x, q), std::max(z[s].y, q));
        }
    return z;
}

// body(row) for every brick row, on threads: a row's sums stay in the caches (a 136^3 furball
// grid's 15k bricks are 27 MiB; a row is under 1 MiB), and a thread the shared machine slows
// leaves the rows after its own to the others.
template <class F> void for_rows(const Layout& g, unsigned threads, F&& body) {
    parallel_for(g.bricks().z, [&](std::size_t row) { body(uint32_t(row)); }, threads, 1);
}

// How many bricks a splat reaches (used: per brick, 1 where one does).
std::size_t kept_bricks(const HairArrays& hair, const Layout& g, const std::vector<glm::vec2>& strand_z,
                        unsigned threads, std::vector<uint8_t>& used) {
    const glm::uvec3 n = g.bricks();
    used.assign(std::size_t(n.x) * n.y * n.z, 0);
    std::vector<std::size_t> kept(g.bricks().z, 0);
    for_rows(g, threads, [&](uint32_t row) {
        splat_row(hair, g, strand_z, row, [&](const Splat& sp, float, const float*) {
            for (int j = 0; j < 8; ++j) {
                const glm::ivec3 c = corner(sp, j);
                if (!g.in_row(c, row)) continue;
                uint8_t& u = used[g.brick_of(c)];
                kept[row] += u ? 0 : 1;
                u = 1;
            }
        }, [] { return false; });
    });
    std::size_t total = 0;
    for (std::size_t k : kept) total += k;
    return total;
}

// L and S's six parts per voxel of one brick, and a zero: eight floats, so a voxel's sums are
// loaded and stored as two whole vectors (with seven the compiler mixed widths, and a load that
// spans two smaller stores waits for both: the bake measured ~10% slower).
using VoxelSums = std::array<float, 8>;
using BrickSums = std::array<VoxelSums, kBrickVoxels>;

// sums[k] += w parts[k], four at a time where SSE is there: GCC 12's own vector code rebuilt the
// parts from scalars at every corner. The same products and sums, so the same bits.
inline void add_scaled(VoxelSums& sums, float w, const float* parts) {
#if defined(__SSE__)
    const __m128 wv = _mm_set1_ps(w);
    for (int k = 0; k < 8; k += 4)
        _mm_storeu_ps(&sums[k], _mm_add_ps(_mm_loadu_ps(&sums[k]), _mm_mul_ps(wv, _mm_loadu_ps(parts + k))));
#else
    for (int k = 0; k < 8; ++k) sums[k] += w * parts[k];
#endif
}

// Every brick a splat reaches with its sums, in one pass: per brick row its bricks in the
// order the splats first reach them (slot: per brick, 0 or 1 + its place in its row's), each
// voxel's sum in the strands' order (the same bits on any number of threads). Gives
// up (false) once more than max_bricks are kept.
bool sum_bricks(const HairArrays& hair, const Layout& g, const std::vector<glm::vec2>& strand_z, unsigned threads,
                std::size_t max_bricks, std::vector<uint32_t>& slot, std::vector<std::deque<BrickSums>>& runs) {
    const glm::uvec3 n = g.bricks();
    slot.assign(std::size_t(n.x) * n.y * n.z, 0u);
    runs.assign(g.bricks().z, {});
    std::atomic<std::size_t> kept{0};
    std::atomic<bool> over{false};
    for_rows(g, threads, [&](uint32_t row) {
        std::deque<BrickSums>& run = runs[row];
        // Consecutive splats mostly share their corners (v / 4 apart): their sums' places are
        // found again only when the low corner moves (null: outside the box or the run's rows).
        glm::ivec3 last(std::numeric_limits<int>::min());
        VoxelSums* at[8] = {};
        splat_row(hair, g, strand_z, row, [&](const Splat& sp, float ld, const float* parts) {
            if (sp.i0 != last) {
                last = sp.i0;
                for (int j = 0; j < 8; ++j) {
                    const glm::ivec3 c = corner(sp, j);
                    at[j] = nullptr;
                    if (!g.in_row(c, row)) continue;
                    uint32_t& place = slot[g.brick_of(c)]; // the run's own rows: no other thread's
                    if (place == 0) {
                        run.emplace_back(); // zeros
                        place = uint32_t(run.size());
                        if (kept.fetch_add(1, std::memory_order_relaxed) + 1 > max_bricks)
                            over.store(true, std::memory_order_relaxed);
                    }
                    at[j] = &run[place - 1][g.in_brick(c)];
                }
            }
            for (int j = 0; j < 8; ++j)
                if (at[j]) add_scaled(*at[j], corner_weight(sp, j) * ld, parts);
        }, [&] { return over.load(std::memory_order_relaxed); });
    });
    return !over.load();
}

uint32_t pack(float a, float b) { return glm::packHalf2x16(glm::vec2(a, b)); }

} // namespace

OcclusionGrid bake_occlusion_grid(const HairArrays& hair, const scene::Mesh* skin, float layer_thickness,
                                  unsigned threads, std::size_t max_bricks) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const auto start = std::chrono::steady_clock::now();
    OcclusionGrid out;
    const Box box = hair_box(hair);
    const double r = layer_neighbourhood_radius(hair, skin);
    const double h = layer_thickness;
    if (!box.valid() || !(r > 0.0) || !(h > 0.0) || !std::isfinite(h)) return out;
    // Finer than R / 4 the strands' own gaps show through the mean field (Sintel's 228 strands
    // measured worse at H / 32 than at H / 8); coarser than H / 8 the fur's height profile blurs.
    float voxel = float(std::clamp(0.25 * r, h / 24.0, h / 8.0));
    const float longest = std::max({box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z});
    voxel = std::max(voxel, longest / float(gpu::kLayerMaxVoxelsPerAxis));
    // A box too large for floats (or a degenerate thickness): no grid, the layer is clear.
    if (!(voxel > 0.0f) || !std::isfinite(voxel) || !std::isfinite(longest)) return out;
    const std::vector<glm::vec2> strand_z = strand_z_ranges(hair);
    Layout g = layout_for(box, voxel);
    std::vector<uint32_t> slot;
    std::vector<std::deque<BrickSums>> runs;
    if (!sum_bricks(hair, g, strand_z, threads, max_bricks, slot, runs)) {
        // Over the cap: the voxel grows, and the layouts tried are only counted (cheaper than summed).
        runs.clear();
        std::vector<uint8_t> used;
        do g = layout_for(box, g.voxel * 1.25f);
        while (kept_bricks(hair, g, strand_z, threads, used) > max_bricks);
        sum_bricks(hair, g, strand_z, threads, max_bricks, slot, runs);
    }

    out.origin = g.origin;
    out.voxel = g.voxel;
    out.voxels = g.voxels;
    out.brick_index.assign(slot.size(), 0u);
    // Each kept brick's place, in brick order, and its sums, in the run of its row.
    std::vector<const BrickSums*> sums;
    const std::size_t per_row = std::size_t(g.bricks().x) * g.bricks().y;
    for (std::size_t b = 0; b < slot.size(); ++b)
        if (slot[b]) {
            sums.push_back(&runs[b / per_row][slot[b] - 1]);
            out.brick_index[b] = uint32_t(sums.size());
        }
    const uint32_t next = uint32_t(sums.size());
    const double inv_v4 = 1.0 / std::pow(double(g.voxel), 4.0);
    out.texels.resize(std::size_t(next) * kBrickVoxels);
    parallel_for(next, [&](std::size_t b) {
        for (uint32_t v = 0; v < kBrickVoxels; ++v) {
            const VoxelSums& e = (*sums[b])[v];
            const double m = double(e[0]) * inv_v4; // M = L S / v^4
            auto c = [&](int k) { return float(m * double(e[std::size_t(k)])); };
            out.texels[b * kBrickVoxels + v] = glm::uvec4(pack(c(1), c(2)), pack(c(3), c(4)), pack(c(5), c(6)), 0u);
        }
    }, threads, 64);
    out.ball = fur_ball(out);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

float fur_ball_exit(const glm::vec3& q, const glm::vec3& w, const glm::vec4& ball) {
    const glm::vec3 d = q - glm::vec3(ball), ad = glm::abs(d);
    const float r = ball.w + gpu::kLayerBallPad + gpu::kLayerBallPadPerVoxel * (2.0f * std::max({ad.x, ad.y, ad.z}) + ball.w);
    float foot;
    const glm::vec3 off = bvh::line_offset(d, w, foot);
    const float h2 = r * r - glm::dot(off, off);
    return h2 < 0.0f ? -1.0f : foot + std::sqrt(h2);
}

float grid_depth(const OcclusionGrid& grid, const glm::vec3& origin, const glm::vec3& w, float start, float stop) {
    if (grid.empty()) return 0.0f;
    // In voxel units: the box is [0, voxels); steps of one voxel from the start.
    const glm::vec3 q = (origin - grid.origin) / grid.voxel;
    const glm::vec3 size(grid.voxels);
    float enter = 0.0f, exit = std::numeric_limits<float>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (w[a] == 0.0f) {
            if (q[a] < 0.0f || q[a] >= size[a]) return 0.0f;
            continue;
        }
        const float t0 = (0.0f - q[a]) / w[a], t1 = (size[a] - q[a]) / w[a];
        enter = std::max(enter, std::min(t0, t1));
        exit = std::min(exit, std::max(t0, t1));
    }
    exit = std::min(exit, fur_ball_exit(q, w, grid.ball));
    const Layout g{grid.origin, grid.voxel, grid.voxels};
    float tau = 0.0f;
    float a = std::max(start / grid.voxel, enter), step = 1.0f;
    for (uint32_t i = 0; i < gpu::kLayerGridSteps && tau <= stop; ++i) {
        const float t = a + 0.5f * step;
        if (t >= exit) break;
        const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor(q + w * t)), glm::ivec3(0), glm::ivec3(grid.voxels) - 1);
        const uint32_t brick = grid.brick_index[g.brick_of(c)];
        if (brick != 0u) {
            const glm::uvec4 v = grid.texels[std::size_t(brick - 1) * kBrickVoxels + g.in_brick(c)];
            const glm::vec2 xy = glm::unpackHalf2x16(v.x), zo = glm::unpackHalf2x16(v.y), oo = glm::unpackHalf2x16(v.z);
            const float m = xy.x * w.x * w.x + xy.y * w.y * w.y + zo.x * w.z * w.z +
                            2.0f * (zo.y * w.x * w.y + oo.x * w.x * w.z + oo.y * w.y * w.z);
            tau += step * std::sqrt(std::max(m, 0.0f));
        }
        a += step;
        step *= gpu::kLayerGridGrowth;
    }
    return tau;
}

} // namespace fg::render
