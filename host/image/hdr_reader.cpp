#include "image/hdr_reader.h"

#include "core/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

namespace fg::image {
namespace {

// New-style RLE is only defined for widths in this range; other widths are always flat.
constexpr uint64_t kMinRleWidth = 8;
constexpr uint64_t kMaxRleWidth = 0x7fff;
constexpr uint64_t kMaxRun = 127;   // a run byte c > 128 repeats the next byte c - 128 times
constexpr std::size_t kMaxHeaderLine = 65536;

class Parser {
public:
    Parser(std::span<const std::byte> bytes, const std::string& source)
        : bytes_(bytes), source_(source) {}

    Image parse() {
        read_header();
        const std::size_t res_at = pos_;
        const std::string res = line("the resolution line");
        const auto [width, height] = resolution(res, res_at);
        check_size(width, height);
        Image image(static_cast<int>(width), static_cast<int>(height));
        Channel& r = image.add("R", SampleType::Float);
        Channel& g = image.add("G", SampleType::Float);
        Channel& b = image.add("B", SampleType::Float);
        std::vector<std::array<uint8_t, 4>> row(width);
        for (uint64_t y = 0; y < height; ++y) {
            read_scanline(row, y);
            for (uint64_t x = 0; x < width; ++x) {
                const std::size_t i = std::size_t(y * width + x);
                const auto& t = row[std::size_t(x)];
                if (t[3] == 0) continue; // black (the planes start at 0)
                const double f = std::ldexp(1.0, int(t[3]) - 136);
                r.values[i] = static_cast<float>((t[0] + 0.5) * f);
                g.values[i] = static_cast<float>((t[1] + 0.5) * f);
                b.values[i] = static_cast<float>((t[2] + 0.5) * f);
            }
        }
        return image;
    }

private:
    [[noreturn]] void fail(std::size_t at, const std::string& problem) const {
        throw InputError(source_ + ": byte " + std::to_string(at) + ": " + problem);
    }

    uint8_t byte_at(std::size_t i) const { return static_cast<uint8_t>(bytes_[i]); }

    // The text up to the next '\n' (a trailing '\r' dropped); `what` names it for errors.
    std::string line(const char* what) {
        const std::size_t start = pos_;
        std::string s;
        while (true) {
            if (pos_ >= bytes_.size()) fail(pos_, std::string("file ends inside ") + what);
            const char c = static_cast<char>(bytes_[pos_++]);
            if (c == '\n') break;
            if (s.size() >= kMaxHeaderLine) fail(start, std::string(what) + " is absurdly long");
            s.push_back(c);
        }
        if (!s.empty() && s.back() == '\r') s.pop_back();
        return s;
    }

    void read_header() {
        // Binary files have no newline to end a "line": look at the signature first.
        if (bytes_.size() < 2 || byte_at(0) != '#' || byte_at(1) != '?')
            fail(0, "not a Radiance HDR file (it does not start with #?RADIANCE or #?RGBE)");
        const std::string magic = line("the first line");
        if (magic != "#?RADIANCE" && magic != "#?RGBE")
            fail(0, "not a Radiance HDR file (the first line must be #?RADIANCE or #?RGBE)");
        while (true) {
            const std::size_t at = pos_;
            const std::string l = line("the header (no blank line ends it)");
            if (l.empty()) return;
            if (l.starts_with("FORMAT=")) {
                const std::string format = l.substr(7);
                if (format == "32-bit_rle_xyze")
                    fail(at, "FORMAT=32-bit_rle_xyze: XYZE files are not supported, only RGBE");
                if (format != "32-bit_rle_rgbe")
                    fail(at, "unknown FORMAT '" + format + "' (expected 32-bit_rle_rgbe)");
            }
        }
    }

    std::pair<uint64_t, uint64_t> resolution(const std::string& res, std::size_t at) const {
        std::istringstream in(res);
        std::string a, b, extra;
        long long n1 = 0, n2 = 0;
        if (!(in >> a >> n1 >> b >> n2) || (in >> extra))
            fail(at, "malformed resolution line '" + res + "' (expected '-Y height +X width')");
        const auto axis = [](const std::string& s) {
            return s.size() == 2 && (s[0] == '-' || s[0] == '+') && (s[1] == 'X' || s[1] == 'Y');
        };
        if (!axis(a) || !axis(b) || a[1] == b[1])
            fail(at, "malformed resolution line '" + res + "' (expected '-Y height +X width')");
        if (a != "-Y" || b != "+X")
            fail(at, "resolution line '" + res +
                         "': only '-Y height +X width' (rows top to bottom, left to right) is supported");
        if (n1 <= 0 || n2 <= 0)
            fail(at, "resolution line '" + res + "': sizes must be positive");
        const auto max = static_cast<long long>(kMaxHdrPixels);
        if (n1 > max || n2 > max || uint64_t(n1) * uint64_t(n2) > kMaxHdrPixels)
            fail(at, "resolution line '" + res + "': more than " + std::to_string(kMaxHdrPixels) +
                         " pixels is not supported");
        return {uint64_t(n2), uint64_t(n1)};
    }

    // The fewest bytes H scanlines of W pixels can take; refusing files shorter than that keeps
    // a lying resolution line from allocating what the file cannot fill.
    void check_size(uint64_t width, uint64_t height) const {
        uint64_t row = 4 * width; // flat
        if (width >= kMinRleWidth && width <= kMaxRleWidth)
            row = std::min(row, 4 + 4 * 2 * ((width + kMaxRun - 1) / kMaxRun));
        const uint64_t need = row * height;
        const uint64_t have = bytes_.size() - pos_;
        if (need > have)
            fail(pos_, std::to_string(width) + "x" + std::to_string(height) +
                           " pixels need at least " + std::to_string(need) +
                           " bytes of scanlines, the file has " + std::to_string(have));
    }

    void need(std::size_t n, uint64_t y) const {
        if (bytes_.size() - pos_ < n)
            fail(pos_, "file ends inside scanline " + std::to_string(y) + " (truncated)");
    }

    void read_scanline(std::vector<std::array<uint8_t, 4>>& row, uint64_t y) {
        const uint64_t width = row.size();
        if (width >= kMinRleWidth && width <= kMaxRleWidth && bytes_.size() - pos_ >= 4 &&
            byte_at(pos_) == 2 && byte_at(pos_ + 1) == 2 && (byte_at(pos_ + 2) & 0x80) == 0) {
            const uint64_t w = (uint64_t(byte_at(pos_ + 2)) << 8) | byte_at(pos_ + 3);
            if (w != width)
                fail(pos_, "scanline " + std::to_string(y) + " is run-length encoded for width " +
                               std::to_string(w) + ", the image is " + std::to_string(width) + " wide");
            pos_ += 4;
            for (int c = 0; c < 4; ++c) read_rle_component(row, c, y);
            return;
        }
        need(std::size_t(4 * width), y);
        for (auto& t : row)
            for (int c = 0; c < 4; ++c) t[std::size_t(c)] = byte_at(pos_++);
    }

    void read_rle_component(std::vector<std::array<uint8_t, 4>>& row, int c, uint64_t y) {
        const std::size_t width = row.size();
        std::size_t x = 0;
        while (x < width) {
            const std::size_t at = pos_;
            need(1, y);
            const unsigned code = byte_at(pos_++);
            const bool run = code > 128;
            const std::size_t n = run ? code - 128 : code;
            if (n > width - x)
                fail(at, "scanline " + std::to_string(y) + ": a " + (run ? "run" : "literal") +
                             " of " + std::to_string(n) + " overflows the " + std::to_string(width) +
                             "-pixel row at pixel " + std::to_string(x));
            if (run) {
                need(1, y);
                const uint8_t v = byte_at(pos_++);
                for (std::size_t k = 0; k < n; ++k) row[x++][std::size_t(c)] = v;
            } else {
                need(n, y);
                for (std::size_t k = 0; k < n; ++k) row[x++][std::size_t(c)] = byte_at(pos_++);
            }
        }
    }

    std::span<const std::byte> bytes_;
    const std::string& source_;
    std::size_t pos_ = 0;
};

} // namespace

Image parse_hdr(std::span<const std::byte> bytes, const std::string& source) {
    return Parser(bytes, source).parse();
}

Image read_hdr(const std::filesystem::path& path) {
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(st)) throw InputError(path.string() + ": no such file");
    if (std::filesystem::is_directory(st))
        throw InputError(path.string() + ": is a directory, not a Radiance HDR file");
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path.string() + ": cannot read: " + ec.message());
    // The largest valid file: the most pixels we accept, flat, behind a long header.
    if (size > kMaxHdrPixels * 4 + kMaxHeaderLine * 64)
        throw InputError(path.string() + ": " + std::to_string(size) + " bytes is too large for a Radiance HDR file");
    std::vector<std::byte> bytes(static_cast<std::size_t>(size));
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
        throw InputError(path.string() + ": cannot read");
    return parse_hdr(bytes, path.string());
}

} // namespace fg::image
