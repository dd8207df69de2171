#pragma once
// The children block of a groom (prep/child_strands.h generates them): its parameters, their
// defaults and bounds in one place (children_json.cpp and docs/scene-format.md follow them).
#include <cstddef>
#include <cstdint>

namespace fg::scene {

enum class ChildMode { Simple, Interpolated };

inline constexpr uint32_t kMaxChildrenPerGuide = 1000;
inline constexpr uint32_t kDefaultChildPoints = 8;
inline constexpr uint32_t kMaxChildPoints = 256;
inline constexpr uint32_t kDefaultChildGuides = 4;
inline constexpr uint32_t kMaxChildGuides = 16;

struct ChildParams {
    uint32_t count = 0;              // children per guide; 0: the guides only
    ChildMode mode = ChildMode::Simple;
    float radius = 0;                // root offsets: a disk of this radius, scene units
    float tip_spread = 0;            // simple: the offset grows to (1 + tip_spread) at the tip
    uint32_t guides = kDefaultChildGuides; // interpolated: guides blended per child
    float clump = 0;                 // [0, 1]: pull toward the own guide at the tip
    float clump_shape = 1;           // clump(s) = clump * s^clump_shape
    float length_variation = 0;      // [0, 1): length fraction uniform in [1 - v, 1]
    float thickness = 0.5f;          // (0, 1]: child radius / guide radius at the same s
    float thickness_variation = 0;   // [0, 1): thickness scaled by uniform [1 - v, 1]
    uint32_t points = 0;             // per child; 0: max(guide points, kDefaultChildPoints)
    uint64_t seed = 1;
    bool keep_guides = true;         // the guides render too
};

struct ChildStats {
    std::size_t children = 0;
    std::size_t dropped = 0;  // children left with fewer than two distinct points
    double seconds = 0;      // wall
    double cpu_seconds = 0;  // the process's CPU time over the generation, all threads
    unsigned threads = 0;
};

inline constexpr uint32_t kNoGuide = 0xffffffffu;

} // namespace fg::scene
