// Balls and the skin: a ball inside a closed skin proves a ray hits it, a ball around the whole
// skin proves a ray misses it.
//
// A ball inside a closed skin (host/bvh/interior_ball.h): a gather ray whose line enters it
// ahead of its origin crosses the skin, so its skin any-hit query would say "hit" and is not
// traced. The line's perpendicular offset, not p^2 > |d|^2 - r^2: that difference cancels to
// ulps of |d|^2, this one keeps ulps of |d| (the radius's margin). w unit. With the origin's
// half (|d|^2 < r2: inside; passes/hair_gather.glsl, skin_balls_seen) the C++ twin is
// bvh::ray_meets_ball.
#ifndef FG_SKIN_BALLS_GLSL
#define FG_SKIN_BALLS_GLSL
#include "lib/ray.glsl"

// The ray's half of the test, d = origin - centre (the origin's half, once per origin):
// whether the line comes nearer the centre than sqrt(r2) ahead of the origin.
bool line_meets_ball_ahead(vec3 d, float r2, vec3 w) {
    float along;
    vec3 e = line_offset(d, w, along);
    return along > 0.0 && dot(e, e) < r2;
}

// The ball around the skin (host/bvh/bounding_ball.h; C++ twin: bvh::ray_may_reach_ball):
// whether a ray from d = origin - centre along unit w may meet it. False proves that the ray
// misses everything inside: it starts outside and its line does not enter the ball ahead.
bool ray_may_reach_ball(vec3 d, float r2, vec3 w) {
    return !(dot(d, d) > r2) || line_meets_ball_ahead(d, r2, w);
}

#endif
