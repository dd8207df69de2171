// Descriptor binding of the environment map (set 0), shared by the host and every pass that
// includes shaders/lib/environment.glsl. Kept apart from other bindings until the project has
// one bindings header; then this constant moves there unchanged.
#ifndef FG_ENVIRONMENT_BINDINGS_H
#define FG_ENVIRONMENT_BINDINGS_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

// Uniform texel buffer (samplerBuffer), RGBA32F texels of the lat-long map.
FG_CONST uint kBindingEnvironmentMap = 12;

FG_END_NAMESPACE
#endif
