// fuzz_make_seeds DATA_DIR OUT_DIR: small valid seed files for the binary-groom fuzz targets,
// cut from the real assets in DATA_DIR (../shared/data): the first strands of each .tfx file
// rewritten as TressFX v3 and v4 and as .hair (with and without the optional arrays). Small
// seeds let libFuzzer mutate whole valid files instead of truncated multi-megabyte ones.
#include "core/error.h"
#include "scene/hair_writer.h"
#include "scene/tfx_reader.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace fs = std::filesystem;
using fg::scene::Groom;

namespace {

Groom first_strands(const Groom& g, std::size_t n) {
    Groom out;
    out.source = g.source;
    out.strand_offsets.push_back(0);
    for (std::size_t s = 0; s < std::min(n, g.strand_count()); ++s) {
        for (uint32_t i = g.strand_offsets[s]; i < g.strand_offsets[s + 1]; ++i) {
            out.points.push_back(g.points[i]);
            out.radii.push_back(0.01f + 0.001f * float(i - g.strand_offsets[s]));
        }
        out.strand_offsets.push_back(static_cast<uint32_t>(out.points.size()));
    }
    return out;
}

template <class T> void put(std::vector<char>& b, T v) {
    const std::size_t at = b.size();
    b.resize(at + sizeof v);
    std::memcpy(b.data() + at, &v, sizeof v);
}

// TressFX needs one vertex count for all strands: use the first strand's.
void write_tfx(const fs::path& path, const Groom& g, int version) {
    const uint32_t per = static_cast<uint32_t>(g.point_count(0));
    std::vector<char> b;
    const uint32_t header = version == 3 ? 296 : 160;
    put(b, version == 3 ? 3.0f : 4.0f);
    uint32_t strands = 0;
    for (std::size_t s = 0; s < g.strand_count(); ++s) strands += g.point_count(s) == per;
    put(b, strands);
    put(b, per);
    b.resize(header, 0);
    const uint32_t positions = header;
    std::memcpy(b.data() + (version == 3 ? 144 : 12), &positions, 4);
    for (std::size_t s = 0; s < g.strand_count(); ++s) {
        if (g.point_count(s) != per) continue;
        for (uint32_t i = g.strand_offsets[s]; i < g.strand_offsets[s + 1]; ++i) {
            put(b, g.points[i].x), put(b, g.points[i].y), put(b, g.points[i].z);
            if (version == 4) put(b, 1.0f);
        }
    }
    const uint32_t thickness = static_cast<uint32_t>(b.size());
    for (uint32_t s = 0; s < strands; ++s) put(b, 1.0f + 0.1f * float(s));
    std::memcpy(b.data() + (version == 3 ? 148 : 24), &thickness, 4);
    std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: fuzz_make_seeds DATA_DIR OUT_DIR\n");
        return 2;
    }
    const fs::path data = argv[1], out = argv[2];
    fs::create_directories(out / "tfx");
    fs::create_directories(out / "hair");
    int n = 0;
    for (const auto& dir : fs::directory_iterator(data)) {
        if (!dir.is_directory()) continue;
        for (const auto& f : fs::directory_iterator(dir.path())) {
            if (f.path().extension() != ".tfx") continue;
            try {
                const Groom g = fg::scene::load_tfx(f.path());
                const std::string stem = f.path().stem().string();
                for (std::size_t strands : {1, 3, 12}) {
                    const Groom cut = first_strands(g, strands);
                    const std::string tag = stem + "_" + std::to_string(strands);
                    write_tfx(out / "tfx" / (tag + "_v3.tfx"), cut, 3);
                    write_tfx(out / "tfx" / (tag + "_v4.tfx"), cut, 4);
                    fg::scene::write_hair(out / "hair" / (tag + ".hair"), cut, "seed from " + stem);
                    Groom uniform = cut;
                    uniform.radii.assign(uniform.radii.size(), 0.02f);
                    fg::scene::write_hair(out / "hair" / (tag + "_uniform.hair"), uniform);
                    n += 4;
                }
            } catch (const fg::InputError& e) {
                std::fprintf(stderr, "fuzz_make_seeds: %s\n", e.what());
                return 1;
            }
        }
    }
    std::printf("fuzz_make_seeds: %d seed files in %s\n", n, out.c_str());
    return n > 0 ? 0 : 1;
}
