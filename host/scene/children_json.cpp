#include "scene/children_json.h"

#include <limits>

namespace fg::scene {

ChildParams parse_children(const JsonValue& value) {
    const JsonObject c(value, {"count", "mode", "radius", "tip_spread", "guides", "clump",
                               "clump_shape", "length_variation", "thickness",
                               "thickness_variation", "points", "seed", "keep_guides"});
    const ChildParams d; // the defaults
    ChildParams p;
    p.count = static_cast<uint32_t>(c.get("count").integer(0, kMaxChildrenPerGuide));
    p.mode = c.choice("mode", "simple", {"simple", "interpolated"}) == "simple" ? ChildMode::Simple
                                                                               : ChildMode::Interpolated;
    p.radius = static_cast<float>(c.get("radius").number(kNonNegative));
    if (c.has("tip_spread") && p.mode != ChildMode::Simple)
        c.fail("tip_spread", "applies to mode 'simple' only (interpolated children take their "
                             "spread from the guides they blend)");
    p.tip_spread = static_cast<float>(c.number("tip_spread", d.tip_spread, {0, 100}));
    if (c.has("guides") && p.mode != ChildMode::Interpolated)
        c.fail("guides", "applies to mode 'interpolated' only (a simple child follows its own guide)");
    p.guides = static_cast<uint32_t>(c.integer("guides", d.guides, 1, kMaxChildGuides));
    p.clump = static_cast<float>(c.number("clump", d.clump, kUnit));
    p.clump_shape = static_cast<float>(c.number("clump_shape", d.clump_shape, {0, 100, true, false}));
    p.length_variation = static_cast<float>(c.number("length_variation", d.length_variation, {0, 1, false, true}));
    p.thickness = static_cast<float>(c.number("thickness", d.thickness, {0, 1, true, false}));
    p.thickness_variation =
        static_cast<float>(c.number("thickness_variation", d.thickness_variation, {0, 1, false, true}));
    if (auto pts = c.find("points")) p.points = static_cast<uint32_t>(pts->integer(2, kMaxChildPoints));
    p.seed = static_cast<uint64_t>(c.integer("seed", 1, 0, std::numeric_limits<uint32_t>::max()));
    p.keep_guides = c.boolean("keep_guides", d.keep_guides);
    return p;
}

} // namespace fg::scene
