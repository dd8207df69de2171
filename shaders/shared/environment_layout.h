// The lighting environment as the passes see it (shaders/lib/environment.glsl), built on the
// host by fg::image::environment_params (host/image/gpu_environment.h). The lat-long map itself
// is a uniform texel buffer of RGBA32F texels, row-major, row 0 at the zenith, bound at
// kBindingEnvironmentMap (bindings.h); a 1x1 dummy when there is no map.
//
// Direction convention (y up): for a unit direction d, rotated into the map's frame first,
//   u = 0.5 + atan(d.x, -d.z) / (2 pi)      (u = 0.5 looks along -z, u grows toward +x)
//   v = acos(d.y) / pi                       (v = 0 is the zenith, row 0)
// texel (i, j) has its centre at ((i + 0.5) / W, (j + 0.5) / H); lookups are bilinear, wrapping
// in u and clamping in v.
#ifndef FG_ENVIRONMENT_LAYOUT_H
#define FG_ENVIRONMENT_LAYOUT_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

// EnvironmentParams::kind; also the value of the passes' kSpecEnvironmentKind.
FG_CONST uint kEnvironmentConstant = 0; // constant_radiance everywhere
FG_CONST uint kEnvironmentSky = 1;      // analytic zenith / horizon / ground gradient
FG_CONST uint kEnvironmentMap = 2;      // lat-long map

// Laid out so that std140 (uniform block), std430 and scalar (push constants, storage) agree:
// every vec3 starts on 16 bytes and is followed by one 4-byte scalar, and the size is a
// multiple of 16. It can therefore be a member of any of the passes' blocks.
struct EnvironmentParams {
    vec3 constant_radiance; // kEnvironmentConstant, intensity not applied
    uint kind;              // kEnvironment*
    vec3 sky_zenith;        // kEnvironmentSky colours, intensity not applied
    float cos_rotation;     // rotation about +y: a map feature at d is seen at R_y(rotation) d
    vec3 sky_horizon;
    float sin_rotation;
    vec3 sky_ground;
    float intensity;        // multiplies every kind
    uint map_width;         // texels; 1 for the dummy
    uint map_height;
    uint pad0;
    uint pad1;
};
FG_CHECK_SIZE(EnvironmentParams, 80);
FG_CHECK_OFFSET(EnvironmentParams, sky_zenith, 16);
FG_CHECK_OFFSET(EnvironmentParams, sky_horizon, 32);
FG_CHECK_OFFSET(EnvironmentParams, sky_ground, 48);
FG_CHECK_OFFSET(EnvironmentParams, map_width, 64);

FG_END_NAMESPACE
#endif
