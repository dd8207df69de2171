// libFuzzer target: .hair reader, and the writer's round trip on whatever the reader accepts.
#include "core/error.h"
#include "fuzz_input.h"
#include "scene/hair_reader.h"
#include "scene/hair_writer.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fg::scene::Groom g;
    try {
        g = fg::scene::parse_hair(fg::fuzz::bytes(data, size), "fuzz.hair");
    } catch (const fg::InputError&) {
        return 0;
    }
    if (g.strand_offsets.back() != g.points.size() || g.radii.size() != g.points.size()) std::abort();
    // A groom the reader returns must write and read back identically (radii are halved and
    // doubled, exact in binary floating point unless they overflow to infinity).
    for (float r : g.radii)
        if (!(r <= 1e37f)) return 0;
    const auto again = fg::scene::parse_hair(fg::scene::serialize_hair(g), "round trip");
    if (again.points != g.points || again.radii != g.radii || again.strand_offsets != g.strand_offsets)
        std::abort();
    return 0;
}
