// Rotation-minimizing frames (docs/model.md 1.1): host/model/frame_ref.h in double and
// shaders/lib/frame.glsl in float (shaders/tests/frame_eval.comp), on random and adversarial
// strands: straight along N_O and along each world axis (where cross(T, up) would fail), kinks of
// 90 and 179 degrees, a hairpin, repeated points, a helix with a known analytic RMF.
#include "lobe_test_layout.h"
#include "lobe_test_util.h"
#include "model/frame_ref.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace fg::test {
namespace {

using namespace fg::test::lobes;
using glm::dvec3;
constexpr double kPi = std::numbers::pi;

struct Strand {
    std::string name;
    std::vector<dvec3> points;
    dvec3 x0;
};

double angle(dvec3 a, dvec3 b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

std::vector<dvec3> line(dvec3 root, dvec3 dir, int n, double step) {
    std::vector<dvec3> p;
    for (int i = 0; i < n; ++i)
        p.push_back(root + double(i) * step * dir);
    return p;
}

std::vector<Strand> adversarial_strands() {
    std::vector<Strand> s;
    const dvec3 n_o = glm::normalize(dvec3(0.3, 0.5, 0.8));
    const dvec3 skin_tangent = glm::normalize(glm::cross(n_o, dvec3(1, 0, 0)));
    s.push_back({"straight along N_O", line({1, 2, 3}, n_o, 12, 0.1), skin_tangent});
    const dvec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int a = 0; a < 6; ++a)
        s.push_back({"straight along axis " + std::to_string(a),
                     line({0.5, -0.25, 2}, axes[a], 10, 0.05),
                     glm::normalize(dvec3(0.6, 0.7, 0.4))});
    // Straight up world z with the skin tangent along world x: exactly where cross(T, up) is 0.
    s.push_back({"straight up z", line({0, 0, 0}, {0, 0, 1}, 8, 0.1), {1, 0, 0}});
    auto kinked = [](double turn_deg, dvec3 axis) {
        std::vector<dvec3> p = line({0, 0, 0}, {0, 0, 1}, 6, 0.1);
        const double a = turn_deg * kPi / 180.0;
        const dvec3 d = std::cos(a) * dvec3(0, 0, 1) + std::sin(a) * glm::normalize(axis);
        for (int i = 1; i <= 5; ++i)
            p.push_back(p[5] + double(i) * 0.1 * d);
        return p;
    };
    s.push_back({"kink 90 planar", kinked(90, {1, 0, 0}), {0, 1, 0}});
    s.push_back({"kink 90 planar, x0 in plane", kinked(90, {1, 0, 0}), {1, 0, 0}});
    s.push_back({"kink 179 planar", kinked(179, {1, 0, 0}), {0.3, 1, 0.2}});
    s.push_back({"kink 179 oblique", kinked(179, {1, 1, 0}), {1, 0, 0}});
    s.push_back({"hairpin 180", kinked(180, {1, 0, 0}), {0, 1, 0}});
    // Two 90-degree kinks in perpendicular planes (a non-planar staircase).
    std::vector<dvec3> stair{{0, 0, 0},     {0, 0, 0.1},     {0, 0, 0.2},     {0.1, 0, 0.2},
                             {0.2, 0, 0.2}, {0.2, 0.1, 0.2}, {0.2, 0.2, 0.2}, {0.2, 0.2, 0.3}};
    s.push_back({"kinks 90 non-planar", stair, {0, 1, 0}});
    // Repeated points: at the root, in the middle (twice), at the tip; all equal; one point.
    std::vector<dvec3> rep = kinked(60, {0, 1, 0});
    rep.insert(rep.begin(), rep.front());
    rep.insert(rep.begin() + 4, rep[4]);
    rep.insert(rep.begin() + 4, rep[4]);
    rep.push_back(rep.back());
    s.push_back({"repeated points", rep, {1, 0, 0}});
    s.push_back({"all points equal", std::vector<dvec3>(5, dvec3(1, 1, 1)), {0, 0, 1}});
    s.push_back({"single point", {dvec3(1, 2, 3)}, {1, 0, 0}});
    s.push_back({"x0 parallel to T", line({0, 0, 0}, {0, 1, 0}, 5, 0.2), {0, 3, 0}});
    return s;
}

std::vector<Strand> random_strands(int count, int points, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Strand> s;
    for (int k = 0; k < count; ++k) {
        Strand st;
        st.name = "random " + std::to_string(k);
        dvec3 p(10 * u(rng), 10 * u(rng), 10 * u(rng));
        dvec3 d = glm::normalize(dvec3(u(rng), u(rng), u(rng)));
        st.x0 = dvec3(u(rng), u(rng), u(rng));
        for (int i = 0; i < points; ++i) {
            st.points.push_back(p);
            if (u(rng) > 0.85)
                st.points.push_back(p); // a repeated point now and then
            // Turn by up to ~100 degrees about a random axis, step 0.01 .. 1.
            const dvec3 r = glm::normalize(glm::cross(d, dvec3(u(rng), u(rng), u(rng))));
            const double a = 0.9 * (u(rng) + 1.0);
            d = glm::normalize(std::cos(a) * d + std::sin(a) * r);
            p += (0.01 + 0.5 * (u(rng) + 1.0)) * d;
        }
        s.push_back(st);
    }
    return s;
}

// The chord direction of step i -> i+1 as the algorithm sees it: the segment, or t_i where the
// segment is degenerate.
dvec3 chord_direction(const std::vector<dvec3>& p, std::size_t i, dvec3 t) {
    const dvec3 d = p[i + 1] - p[i];
    const double l = glm::length(d);
    const double scale =
        std::max({std::abs(p[i].x), std::abs(p[i].y), std::abs(p[i].z), std::abs(p[i + 1].x),
                  std::abs(p[i + 1].y), std::abs(p[i + 1].z)});
    return l > 1e-9 * std::max(scale, 1e-300) ? d / l : t;
}

// Orthonormal, right-handed, the tangent as documented, the first x the projected x0, and
// rotation-minimizing: consecutive x axes turn by at most the polyline's tangent turning
// angle(t_i, c) + angle(c, t_{i+1}) between the two points (c the chord), plus eps.
void check_frames(const Strand& s, const std::vector<model::Frame>& f, double ortho_tol,
                  double tangent_tol, double turn_eps, double* worst_turn_excess) {
    ASSERT_EQ(f.size(), s.points.size()) << s.name;
    const std::vector<dvec3> t = model::polyline_tangents(s.points, s.x0);
    for (std::size_t i = 0; i < f.size(); ++i) {
        const model::Frame& a = f[i];
        EXPECT_NEAR(glm::length(a.t), 1.0, ortho_tol) << s.name << " point " << i;
        EXPECT_NEAR(glm::length(a.x), 1.0, ortho_tol) << s.name << " point " << i;
        EXPECT_NEAR(glm::length(a.y), 1.0, ortho_tol) << s.name << " point " << i;
        EXPECT_NEAR(glm::dot(a.t, a.x), 0.0, ortho_tol) << s.name << " point " << i;
        EXPECT_NEAR(glm::dot(a.t, a.y), 0.0, ortho_tol) << s.name << " point " << i;
        EXPECT_NEAR(glm::dot(a.x, a.y), 0.0, ortho_tol) << s.name << " point " << i;
        EXPECT_NEAR(glm::dot(glm::cross(a.t, a.x), a.y), 1.0, ortho_tol)
            << s.name << " point " << i;
        EXPECT_LE(glm::length(a.t - t[i]), tangent_tol) << s.name << " point " << i;
    }
    if (f.empty())
        return;
    const dvec3 x0p = s.x0 - glm::dot(s.x0, t[0]) * t[0];
    if (glm::length(x0p) > 1e-6 * glm::length(s.x0)) {
        // x0 projected off the tangent inherits the tangent's error.
        EXPECT_LE(glm::length(f[0].x - glm::normalize(x0p)), tangent_tol) << s.name << ": first x";
    }
    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
        const dvec3 c = chord_direction(s.points, i, t[i]);
        const double bound = angle(t[i], c) + angle(c, t[i + 1]);
        const double turn = angle(f[i].x, f[i + 1].x);
        *worst_turn_excess = std::max(*worst_turn_excess, turn - bound);
        EXPECT_LE(turn, bound + turn_eps)
            << s.name << " step " << i << ": x turns by " << turn << ", the tangent by " << bound;
    }
}

TEST(FrameRef, OrthonormalContinuousAndRotationMinimizingOnAdversarialAndRandomStrands) {
    std::vector<Strand> all = adversarial_strands();
    for (Strand& s : random_strands(64, 40, 7))
        all.push_back(std::move(s));
    double worst = -1.0;
    for (const Strand& s : all) {
        const auto f = model::rotation_minimizing_frames(s.points, s.x0);
        // Double rounding: a few ulps of 1 per step, re-orthonormalized at every step.
        check_frames(s, f, 1e-12, 1e-12, 1e-12, &worst);
    }
    std::printf("C++ frames: max (x turn - tangent turn) over all steps %.3g rad\n", worst);
    EXPECT_TRUE(model::rotation_minimizing_frames({}, {1, 0, 0}).empty());
}

TEST(FrameRef, StraightAndPlanarStrandsKeepTheirFrame) {
    for (const Strand& s : adversarial_strands()) {
        const auto f = model::rotation_minimizing_frames(s.points, s.x0);
        const bool straight = s.name.rfind("straight", 0) == 0 || s.name == "all points equal" ||
                              s.name == "x0 parallel to T";
        for (std::size_t i = 1; straight && i < f.size(); ++i) {
            EXPECT_LE(glm::length(f[i].x - f[0].x), 1e-14) << s.name << " " << i;
            EXPECT_LE(glm::length(f[i].t - f[0].t), 1e-14) << s.name << " " << i;
        }
    }
    // A planar strand whose x0 is the plane normal keeps x on the normal: the exact RMF of a
    // planar curve (reflections in planes containing the normal fix it). Kinks up to 179 deg.
    for (double turn : {30.0, 90.0, 150.0, 179.0}) {
        std::vector<dvec3> p;
        dvec3 q(0, 0, 0), d(0, 0, 1);
        for (int i = 0; i < 12; ++i) {
            p.push_back(q);
            const double a = (i % 2 ? 1.0 : -0.5) * turn * kPi / 180.0;
            d = glm::normalize(std::cos(a) * d +
                               std::sin(a) * glm::normalize(glm::cross(dvec3(0, 1, 0), d)));
            q += 0.1 * d;
        }
        const auto f = model::rotation_minimizing_frames(p, {0, 1, 0});
        for (std::size_t i = 0; i < f.size(); ++i)
            EXPECT_LE(glm::length(f[i].x - dvec3(0, 1, 0)), 1e-12) << turn << " deg, point " << i;
    }
    // Repeated points carry the frame exactly.
    const Strand rep = adversarial_strands()[14];
    ASSERT_EQ(rep.name, "repeated points");
    const auto f = model::rotation_minimizing_frames(rep.points, rep.x0);
    for (std::size_t i = 0; i + 1 < rep.points.size(); ++i) {
        if (rep.points[i] != rep.points[i + 1])
            continue;
        EXPECT_EQ(f[i].x, f[i + 1].x) << i;
        EXPECT_EQ(f[i].t, f[i + 1].t) << i;
    }
}

TEST(FrameRef, HelixFollowsTheAnalyticRotationMinimizingFrame) {
    // Helix (R cos u, R sin u, b u), u = s / c, c = sqrt(R^2 + b^2): curvature R / c^2, torsion
    // b / c^2. Its RMF is x(s) = cos(a) N + sin(a) B with a(s) = a0 - torsion s (Frenet N, B).
    // Sampled at m points over two turns, the polyline's frames follow it to O(h^2): the chord
    // bisector tangents are off the curve's by O(h^2) and double reflection is O(h^4) per step.
    const double r = 1.0, b = 0.4, c = std::sqrt(r * r + b * b), tau = b / (c * c);
    for (int m : {100, 400}) {
        const double u_end = 4.0 * kPi;
        std::vector<dvec3> p;
        for (int i = 0; i < m; ++i) {
            const double u = u_end * i / (m - 1);
            p.push_back({r * std::cos(u), r * std::sin(u), b * u});
        }
        auto frenet = [&](double u, dvec3& t, dvec3& n, dvec3& bn) {
            t = dvec3(-r * std::sin(u), r * std::cos(u), b) / c;
            n = dvec3(-std::cos(u), -std::sin(u), 0.0);
            bn = glm::cross(t, n);
        };
        dvec3 t0, n0, b0;
        frenet(0.0, t0, n0, b0);
        const dvec3 x0 = std::cos(0.3) * n0 + std::sin(0.3) * b0;
        const auto f = model::rotation_minimizing_frames(p, x0);
        double worst = 0.0;
        for (int i = 0; i < m; ++i) {
            const double u = u_end * i / (m - 1);
            dvec3 t, n, bn;
            frenet(u, t, n, bn);
            const double a = 0.3 - tau * (u * c);
            dvec3 x = std::cos(a) * n + std::sin(a) * bn;
            x = glm::normalize(x - glm::dot(x, f[i].t) * f[i].t); // into the discrete frame's plane
            worst = std::max(worst, angle(f[i].x, x));
        }
        const double h = u_end * c / (m - 1);
        std::printf(
            "helix, %d points (h = %.4f): max angle to the analytic RMF %.3g rad (%.3f h^2)\n", m,
            h, worst, worst / (h * h));
        EXPECT_LE(worst, 0.5 * h * h) << m << " points";
    }
}

TEST(FrameRef, FramesMoveContinuouslyWithTheStrand) {
    // Frame to frame: moving every point by up to 1e-7 moves every frame by O(1e-7) times the
    // conditioning of the tangents (1 / segment length and 1 / |d_in + d_out| at a kink, here at
    // most ~200), so within 1e-4.
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const Strand& s : random_strands(16, 40, 11)) {
        std::vector<dvec3> moved = s.points;
        for (std::size_t i = 0; i < moved.size(); ++i) {
            if (i > 0 && s.points[i] == s.points[i - 1]) {
                moved[i] = moved[i - 1]; // keep repeats repeated
            } else {
                moved[i] += 1e-7 * dvec3(u(rng), u(rng), u(rng));
            }
        }
        const auto a = model::rotation_minimizing_frames(s.points, s.x0);
        const auto b =
            model::rotation_minimizing_frames(moved, s.x0 + 1e-7 * dvec3(u(rng), u(rng), u(rng)));
        for (std::size_t i = 0; i < a.size(); ++i)
            EXPECT_LE(glm::length(a[i].x - b[i].x), 1e-4) << s.name << " " << i;
    }
}

class FrameGpu : public GpuTest {};

TEST_F(FrameGpu, GlslFramesAreOrthonormalRotationMinimizingAndMatchTheReference) {
    std::vector<Strand> all = adversarial_strands();
    for (Strand& s : random_strands(64, 40, 21))
        all.push_back(std::move(s));
    // The device sees float points: the reference runs on the same rounded points.
    std::vector<gpu::FrameEvalStrand> strands;
    std::vector<glm::vec3> points;
    for (Strand& s : all) {
        for (dvec3& p : s.points)
            p = dvec3(glm::vec3(p));
        s.x0 = dvec3(glm::vec3(s.x0));
        strands.push_back({glm::vec3(s.x0), uint32_t(points.size()), uint32_t(s.points.size())});
        for (const dvec3& p : s.points)
            points.push_back(glm::vec3(p));
    }
    vk::Context& c = ctx();
    vk::Buffer sb(c, strands.size() * sizeof(gpu::FrameEvalStrand),
                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Device, "frame strands");
    vk::Buffer pb(c, points.size() * sizeof(glm::vec3), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                  vk::MemoryUse::Device, "frame points");
    vk::Buffer fb(c, points.size() * sizeof(gpu::FrameEvalOut),
                  VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  vk::MemoryUse::Device, "frames");
    sb.upload(std::span<const gpu::FrameEvalStrand>(strands));
    pb.upload(std::span<const glm::vec3>(points));
    vk::ComputePipeline pipeline(
        c, {"frame eval",
            spirv_test::find("test_frame_eval"),
            {{gpu::kFrameEvalBindingStrands, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
             {gpu::kFrameEvalBindingPoints, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
             {gpu::kFrameEvalBindingFrames, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
            {},
            sizeof(gpu::FrameEvalPush)});
    vk::DescriptorSet set(c, pipeline);
    set.bind(gpu::kFrameEvalBindingStrands, sb)
        .bind(gpu::kFrameEvalBindingPoints, pb)
        .bind(gpu::kFrameEvalBindingFrames, fb);
    vk::CommandBatch batch(c, "frame eval");
    batch.fill(fb, 0xffffffffu);
    batch.dispatch(set, gpu::FrameEvalPush{uint32_t(strands.size())},
                   vk::group_count(strands.size(), gpu::kFrameEvalGroupSize));
    batch.submit_and_wait();
    const auto out = fb.download_all<gpu::FrameEvalOut>();

    double worst_turn = -1.0, worst_diff = 0.0;
    for (std::size_t k = 0; k < all.size(); ++k) {
        const Strand& s = all[k];
        const auto ref = model::rotation_minimizing_frames(s.points, s.x0);
        std::vector<model::Frame> g(s.points.size());
        for (std::size_t i = 0; i < g.size(); ++i) {
            const gpu::FrameEvalOut& o = out[strands[k].first + i];
            g[i] = {dvec3(o.t), dvec3(o.x), dvec3(o.y)};
        }
        // Float: orthonormal to a few ulps after each step's Gram-Schmidt (1e-5 is generous);
        // the turn bound gets the same slack (angles of float vectors near 1e-7, times the
        // tangent conditioning below).
        // The float tangent against the double one of the same points is conditioned like the
        // frames below (a kink amplifies its rounding by 1 / |d_in + d_out|), so it gets their
        // bound, 5e-5, not the orthonormality one (measured up to 1.05e-5 at a random kink).
        check_frames(s, g, 1e-5, 5e-5, 1e-5, &worst_turn);
        // Against the double reference: each step adds a few roundings (~4u, u = 2^-24) that
        // the later steps carry rigidly, so errors add along the strand (~45 steps here), and a
        // kink's tangent amplifies its own by 1 / |d_in + d_out| (115 at 179 degrees):
        // 4u (45 + 115) = 3.8e-5; we allow 5e-5. Hairpin steps (no continuous answer) excluded.
        if (s.name == "hairpin 180")
            continue;
        for (std::size_t i = 0; i < g.size(); ++i) {
            const double d =
                std::max(glm::length(g[i].x - ref[i].x), glm::length(g[i].t - ref[i].t));
            worst_diff = std::max(worst_diff, d);
            EXPECT_LE(d, 5e-5) << s.name << " point " << i;
        }
    }
    std::printf("GLSL frames: max (x turn - tangent turn) %.3g rad, max |GLSL - C++| %.3g\n",
                worst_turn, worst_diff);
}

} // namespace
} // namespace fg::test
