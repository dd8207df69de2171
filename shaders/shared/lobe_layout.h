// Constants of the hair lobe library (shaders/lib/cone_shell.glsl, raised_triangular.glsl,
// kajiya_kay.glsl, frame.glsl, strand_samples.glsl) that the host's double-precision reference
// (host/model/*_ref.h) must share with the GLSL bit for bit. docs/model.md 1.1-1.4 and 1.6.
#ifndef FG_LOBE_LAYOUT_H
#define FG_LOBE_LAYOUT_H
#include "host_device.h"

FG_BEGIN_NAMESPACE

// Which cone-shell lobe a weight or a sample is for.
FG_CONST uint kLobeDiffuse = 0;  // w_d = max(0, cos phi)
FG_CONST uint kLobeSpecular = 1; // w_s = cos(phi) * max(0, 1 - |phi| / h)

// A shell whose half-width h = (th_max - th_min) / 2 is at most this is thin: its lobe weights
// are a delta on the cone th_mid. 2^-22 rad is below the angular resolution of a float unit
// vector near the equator (about 2^-24 per component), so no float direction could resolve a
// taper across it. Thin shells still sample valid unit directions; every sample then carries
// weight 1, so both estimators return the azimuthal average of L on the cone, which is the
// limit h -> 0 of the normalized lobe integral (see cone_shell.glsl).
FG_CONST float kConeShellThinHalfWidth = 2.384185791015625e-7f; // 2^-22

// Canonical per-strand sample streams (docs/model.md 1.6): one set per lobe, so the diffuse and
// specular gathers of a strand are not correlated with each other.
FG_CONST uint kStrandStreamDiffuse = 0;
FG_CONST uint kStrandStreamSpecular = 1;
// Largest sample set: n * n must stay below 2^30 in the set's integer arithmetic.
FG_CONST uint kStrandSamplesMax = 32768;

FG_END_NAMESPACE
#endif
