// Integer division without an integer divide: lavapipe scalarizes those (one per SIMD lane,
// tens of cycles each), and in a per-sample or per-ray loop they cost more than the arithmetic
// around them. Exact: the float quotient is within 1 of the true one, one integer step corrects.
#ifndef FG_DIVIDE_GLSL
#define FG_DIVIDE_GLSL

// (floor(x / d), x mod d) for d >= 1, x < 2^31 and x / d < 2^20, with inv about 1 / d (a few ulps
// off is fine: the estimate's error stays under 1 for such quotients).
uvec2 divmod_small(uint x, uint d, float inv) {
    uint q = uint(float(x) * inv);
    int r = int(x) - int(q * d);
    if (r < 0) {
        --q;
        r += int(d);
    } else if (r >= int(d)) {
        ++q;
        r -= int(d);
    }
    return uvec2(q, uint(r));
}

#endif
