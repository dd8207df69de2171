#pragma once
// A seeded procedural groom grown on any skin mesh. Roots are area-weighted on the triangles;
// each strand grows along the interpolated skin normal, droops under gravity, curls, and is
// pulled toward its clump's guide strand. Every random number comes from stable_random.h keyed
// by (seed, strand, stream), and the math is IEEE-exact operations plus stable_sincos, so one
// seed gives the same bytes on every machine and standard library.
#include "scene/groom.h"
#include "scene/mesh.h"

#include <cstdint>

namespace fg::scene {

struct GrowParams {
    uint64_t seed = 1;
    uint32_t count = 0;          // strands; when 0, `density` decides
    double density = 0.0;        // strands per unit of skin area (used when count == 0)
    float length = 1.0f;         // scene units, root to tip along the strand
    float length_variation = 0;  // lengths are uniform in length * [1 - v, 1 + v], v in [0, 1]
    uint32_t points = 16;        // control points per strand, >= 2
    float curl_radius = 0;       // helix radius around the strand's centre line, scene units
    float curl_turns = 0;        // helix turns from root to tip
    float gravity = 0;           // droop: the direction at arc fraction s is N + gravity * s * (0,-1,0)
    uint32_t clump_count = 0;    // clump guides; each strand follows its nearest guide's root
    float clump_strength = 0;    // in [0, 1]: the tip moves this far toward its guide's tip
    float root_radius = 0.01f;   // strand radius at the root, scene units
    float tip_radius = 0.0025f;  // ... and at the tip (linear in between)
};

inline constexpr uint32_t kMaxProceduralStrands = 10'000'000;
inline constexpr uint32_t kMaxProceduralPoints = 256;
inline constexpr uint32_t kMaxClumps = 4096;

// The strand count `p` asks for on `skin` (count, or density x area rounded).
uint64_t procedural_strand_count(const Mesh& skin, const GrowParams& p);

// Throws InputError (naming the parameter) for parameters outside their ranges, a skin with no
// area, or more than kMaxProceduralStrands strands.
Groom grow_groom(const Mesh& skin, const GrowParams& p);

} // namespace fg::scene
