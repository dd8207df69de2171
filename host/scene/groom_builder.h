#pragma once
// The one place that decides which strands a groom keeps, shared by every groom source (TressFX,
// .hair, procedural), so all of them drop and count bad strands the same way:
// - a strand with a non-finite coordinate or radius, or a negative radius, is dropped;
// - a point equal to the one before it is merged into it (a zero-length segment has no
//   tangent); points that differ, however little, are kept: the bear has strands a few float
//   ulps long, and the frames (model/frame_ref.h) carry across tiny segments anyway;
// - a strand left with one point is dropped: "zero length" if it had several, else "single point".
#include "scene/groom.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <span>
#include <string>

namespace fg::scene {

struct StrandDrops {
    std::size_t single_point = 0; // the file gave one point
    std::size_t zero_length = 0;  // several points, all at the same place
    std::size_t non_finite = 0;   // NaN or Inf in a coordinate or radius, or a negative radius
    std::size_t total() const { return single_point + zero_length + non_finite; }
    // "12 strands (single point), 3 strands (non-finite)"; empty when nothing was dropped.
    std::string summary() const;
};

class GroomBuilder {
public:
    explicit GroomBuilder(std::string source);

    void reserve(std::size_t strands, std::size_t points);
    // Adds one strand (root first); `radii` is empty (then every radius is 0, set later) or one
    // per point. Returns false when the strand was dropped (and counted).
    bool add_strand(std::span<const glm::vec3> points, std::span<const float> radii);

    const StrandDrops& drops() const { return drops_; }
    std::size_t strand_count() const { return groom_.strand_count(); }
    // Throws InputError when no strand survived; `drops` receives the counts when not null.
    Groom finish(StrandDrops* drops = nullptr);

private:
    Groom groom_;
    StrandDrops drops_;
};

} // namespace fg::scene
