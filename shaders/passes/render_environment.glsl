// The environment as the render passes see it: its parameters from the frame uniforms and its
// kind as a specialization constant, so the kinds a scene does not use compile away. Needs
// render_common.glsl.
#ifndef FG_RENDER_ENVIRONMENT_GLSL
#define FG_RENDER_ENVIRONMENT_GLSL

#define FG_ENVIRONMENT_PARAMS frame.environment
#define FG_ENVIRONMENT_KIND ENVIRONMENT_KIND
layout(constant_id = kSpecEnvironmentKind) const uint ENVIRONMENT_KIND = kEnvironmentSky;
#include "lib/environment.glsl"

#endif
