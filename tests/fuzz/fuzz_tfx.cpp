// libFuzzer target: TressFX .tfx reader.
#include "core/error.h"
#include "fuzz_input.h"
#include "scene/tfx_reader.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const fg::scene::Groom g = fg::scene::parse_tfx(fg::fuzz::bytes(data, size), "fuzz.tfx");
        // What the reader promises: consistent offsets, one radius per point, >= 2 points each.
        if (g.strand_offsets.back() != g.points.size() || g.radii.size() != g.points.size())
            std::abort();
        for (std::size_t s = 0; s < g.strand_count(); ++s)
            if (g.point_count(s) < 2) std::abort();
    } catch (const fg::InputError&) {
    }
    return 0;
}
