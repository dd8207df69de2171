// A ball inside a closed skin (host/bvh/interior_ball.h): a gather ray whose line enters it
// ahead of its origin crosses the skin, so its skin any-hit query would say "hit" and is not
// traced. The line's perpendicular offset, not p^2 > |d|^2 - r^2: that difference cancels to
// ulps of |d|^2, this one keeps ulps of |d| (the radius's margin). w unit. C++ twin:
// bvh::ray_meets_ball.
#ifndef FG_SKIN_INTERIOR_GLSL
#define FG_SKIN_INTERIOR_GLSL

bool ray_meets_ball(vec4 ball, vec3 origin, vec3 w) {
    vec3 d = origin - ball.xyz;
    float p = dot(d, w);
    vec3 e = d - p * w;
    float r2 = ball.w * ball.w;
    return dot(d, d) < r2 || (p < 0.0 && dot(e, e) < r2);
}

#endif
