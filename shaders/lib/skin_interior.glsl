// A ball inside a closed skin (host/bvh/interior_ball.h): a gather ray whose line enters it
// ahead of its origin crosses the skin, so its skin any-hit query would say "hit" and is not
// traced. w unit. C++ twin: bvh::ray_meets_ball.
#ifndef FG_SKIN_INTERIOR_GLSL
#define FG_SKIN_INTERIOR_GLSL

bool ray_meets_ball(vec4 ball, vec3 origin, vec3 w) {
    vec3 d = origin - ball.xyz;
    float p = dot(d, w), q = dot(d, d) - ball.w * ball.w;
    return q < 0.0 || (p < 0.0 && p * p > q);
}

#endif
