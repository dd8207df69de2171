#pragma once
// A tiny Radiance .hdr encoder for the tests, written independently of the reader: the header,
// flat scanlines and new-style run-length scanlines (runs where 3+ bytes repeat, literals
// otherwise), plus Ward's float -> RGBE conversion.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fg::test {

using Rgbe = std::array<uint8_t, 4>;

inline Rgbe float_to_rgbe(float r, float g, float b) {
    const float m = std::max(r, std::max(g, b));
    if (m < 1e-32f) return {0, 0, 0, 0};
    int e = 0;
    const float scale = std::frexp(m, &e) * 256.0f / m; // frexp: m = f * 2^e, f in [0.5, 1)
    return {uint8_t(r * scale), uint8_t(g * scale), uint8_t(b * scale), uint8_t(e + 128)};
}

inline void append(std::vector<std::byte>& out, const std::string& s) {
    for (char c : s) out.push_back(std::byte(uint8_t(c)));
}

inline void append_rle_row(std::vector<std::byte>& out, const std::vector<Rgbe>& row) {
    const std::size_t w = row.size();
    out.push_back(std::byte{2});
    out.push_back(std::byte{2});
    out.push_back(std::byte(uint8_t(w >> 8)));
    out.push_back(std::byte(uint8_t(w & 255)));
    for (std::size_t c = 0; c < 4; ++c) {
        std::size_t x = 0;
        while (x < w) {
            std::size_t run = 1;
            while (x + run < w && run < 127 && row[x + run][c] == row[x][c]) ++run;
            if (run >= 3) {
                out.push_back(std::byte(uint8_t(128 + run)));
                out.push_back(std::byte(row[x][c]));
                x += run;
                continue;
            }
            // Literal up to the next run of 3 (or 128 bytes).
            std::size_t n = 0;
            while (x + n < w && n < 128) {
                if (x + n + 2 < w && row[x + n][c] == row[x + n + 1][c] && row[x + n][c] == row[x + n + 2][c])
                    break;
                ++n;
            }
            if (n == 0) n = 1;
            out.push_back(std::byte(uint8_t(n)));
            for (std::size_t k = 0; k < n; ++k) out.push_back(std::byte(row[x + k][c]));
            x += n;
        }
    }
}

inline void append_flat_row(std::vector<std::byte>& out, const std::vector<Rgbe>& row) {
    for (const Rgbe& t : row)
        for (uint8_t b : t) out.push_back(std::byte(b));
}

// rows[y][x]; rle[y] picks the encoding of each row (empty: all RLE).
inline std::vector<std::byte> encode_hdr(const std::vector<std::vector<Rgbe>>& rows,
                                         std::vector<bool> rle = {},
                                         const std::string& header = "#?RADIANCE\n# test\nFORMAT=32-bit_rle_rgbe\n\n") {
    std::vector<std::byte> out;
    append(out, header);
    append(out, "-Y " + std::to_string(rows.size()) + " +X " + std::to_string(rows[0].size()) + "\n");
    for (std::size_t y = 0; y < rows.size(); ++y) {
        if (rle.empty() || rle[y])
            append_rle_row(out, rows[y]);
        else
            append_flat_row(out, rows[y]);
    }
    return out;
}

} // namespace fg::test
