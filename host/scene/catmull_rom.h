#pragma once
// Refining sparse strands (the bear's guide strands have 4 points over ~4 units) on a
// centripetal Catmull-Rom spline (alpha = 1/2: Yuksel, Schaefer and Keyser 2011 show it has no
// cusps or self-intersections within a segment) through the original points.
#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace fg::scene {

// Splits every segment into `pieces` parts along the spline; the original points are kept
// exactly (they are the knots), so the result has (n - 1) * pieces + 1 points. The end
// segments use phantom points extrapolated from the parabola through the last three points
// (3 P_0 - 3 P_1 + P_2), which keeps an arc's curvature at the ends (a mirrored phantom,
// 2 P_0 - P_1, flattens them: on a quarter circle in 3 segments it strays 2% of the radius
// off the circle, the parabola 0.5%); a two-point strand stays straight.
// Radii are interpolated linearly between the originals. Needs n >= 2 distinct consecutive
// points (GroomBuilder guarantees it).
void catmull_rom_refine(std::span<const glm::vec3> points, std::span<const float> radii,
                        std::size_t pieces, std::vector<glm::vec3>& out_points,
                        std::vector<float>& out_radii);

} // namespace fg::scene
