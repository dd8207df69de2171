// Raised-triangular importance sampling of xi1 (docs/model.md 1.4): density on [0, 1]
//     p(x) = 4/9 (5/2 - |x - 1/2|)          (8/9 at the ends, 10/9 in the middle)
// drawn by the sketch's inverse CDF
//     x = sqrt((8 + 9 xi) / 2) - 2   for xi <= 1/2,     x = 3 - sqrt((17 - 9 xi) / 2)   above.
// Each branch is a chain of monotone float operations (a product, a sum, sqrt, a subtraction
// that is exact by Sterbenz), so the float map is monotone; the clamps at 1/2 keep the junction
// monotone even where sqrt(6.25) is not exactly 2.5. Absolute error < 3e-7 (a few roundings of
// numbers below 8, shrunk by sqrt's derivative 1/4), uniform over [0, 1]: the cone shell only
// uses x as a position across the shell, so absolute precision is the one that matters.
// The solid-angle pdf of a direction drawn this way is p(x) / Omega (cone_shell_pdf).
#ifndef FG_RAISED_TRIANGULAR_GLSL
#define FG_RAISED_TRIANGULAR_GLSL

float raised_triangular_pdf(float x) {
    return (x >= 0.0 && x <= 1.0) ? (4.0 / 9.0) * (2.5 - abs(x - 0.5)) : 0.0;
}

// F(x) = (8x + 2x^2) / 9 for x <= 1/2, 1 - F(1 - x) above.
float raised_triangular_cdf(float x) {
    float c = clamp(x, 0.0, 1.0);
    float a = min(c, 1.0 - c);
    float f = (8.0 * a + 2.0 * a * a) / 9.0;
    return c <= 0.5 ? f : 1.0 - f;
}

// xi in [0, 1] -> x in [0, 1], distributed with density p.
float raised_triangular_warp(float xi) {
    float u = clamp(xi, 0.0, 1.0);
    if (u <= 0.5) return clamp(sqrt(4.0 + 4.5 * u) - 2.0, 0.0, 0.5);
    return clamp(3.0 - sqrt(8.5 - 4.5 * u), 0.5, 1.0);
}

#endif
