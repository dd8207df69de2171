#include "scene/obj_reader.h"

#include "core/error.h"
#include "core/finite.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <unordered_map>
#include <vector>

namespace fg::scene {
namespace {

constexpr int64_t kNoIndex = std::numeric_limits<int64_t>::min();

// One face corner as written: 0-based indices, negative ones already resolved against the
// counts at that line, possibly out of range (checked once the whole file is read, since
// forward references are legal in some exporters' files).
struct Corner {
    int64_t position;
    int64_t normal; // kNoIndex: no vn
};

struct Cursor {
    std::string_view line;
    std::size_t pos = 0;

    void skip_space() {
        while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\v' ||
                                     line[pos] == '\f'))
            ++pos;
    }
    std::string_view token() {
        skip_space();
        const std::size_t start = pos;
        while (pos < line.size() && line[pos] != ' ' && line[pos] != '\t' && line[pos] != '\v' &&
               line[pos] != '\f')
            ++pos;
        return line.substr(start, pos - start);
    }
};

class Parser {
public:
    Parser(const std::string& source, const glm::mat4& transform)
        : source_(source), transform_(transform) {}

    Mesh run(std::string_view text);

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(source_ + ":" + std::to_string(line_no_) + ": " + what);
    }
    float number(std::string_view tok, const char* what) const;
    void read_vector(Cursor& c, std::vector<glm::vec3>& out, const char* what);
    void read_face(Cursor& c);
    int64_t resolve(std::string_view digits, int64_t count, std::string_view tok) const;
    Mesh assemble();

    const std::string& source_;
    glm::mat4 transform_;
    std::size_t line_no_ = 0;
    std::vector<glm::vec3> positions_;
    std::vector<glm::vec3> normals_;
    int64_t texcoords_ = 0;
    std::vector<Corner> corners_; // three per fanned triangle
};

float Parser::number(std::string_view tok, const char* what) const {
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1); // from_chars refuses a leading '+'
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec == std::errc::result_out_of_range) {
        // Too large (or too small) for a float: the coordinate is unusable, not the syntax.
        const bool negative = !tok.empty() && tok[0] == '-';
        v = std::numeric_limits<float>::infinity() * (negative ? -1.0f : 1.0f);
    } else if (ec != std::errc() || end != tok.data() + tok.size()) {
        fail(std::string(what) + ": '" + std::string(tok.substr(0, 32)) + "' is not a number");
    }
    return v;
}

void Parser::read_vector(Cursor& c, std::vector<glm::vec3>& out, const char* what) {
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
        const std::string_view tok = c.token();
        if (tok.empty()) fail(std::string(what) + " needs 3 numbers, got " + std::to_string(i));
        v[i] = number(tok, what);
    }
    // Extra numbers (w, or the vertex colours some exporters append) must still be numbers.
    for (std::string_view tok = c.token(); !tok.empty(); tok = c.token()) number(tok, what);
    out.push_back(v);
}

int64_t Parser::resolve(std::string_view digits, int64_t count, std::string_view tok) const {
    int64_t i = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), i);
    if (ec == std::errc::result_out_of_range) return -1; // out of range: dropped, not a syntax error
    if (ec != std::errc() || end != digits.data() + digits.size())
        fail("bad vertex reference '" + std::string(tok.substr(0, 32)) + "'");
    if (i > 0) return i - 1;
    if (i < 0) return count + i; // -1 is the last one so far; below zero stays out of range
    return -1;                   // 0 is never a valid OBJ index
}

void Parser::read_face(Cursor& c) {
    std::vector<Corner>& out = corners_;
    Corner first{}, prev{};
    int n = 0;
    for (std::string_view tok = c.token(); !tok.empty(); tok = c.token()) {
        // v, v/vt, v//vn or v/vt/vn
        const std::size_t s1 = tok.find('/');
        const std::string_view v = tok.substr(0, s1);
        std::string_view vt, vn;
        if (s1 != std::string_view::npos) {
            const std::string_view rest = tok.substr(s1 + 1);
            const std::size_t s2 = rest.find('/');
            vt = rest.substr(0, s2);
            if (s2 != std::string_view::npos) {
                vn = rest.substr(s2 + 1);
                if (vn.empty() || vn.find('/') != std::string_view::npos)
                    fail("bad vertex reference '" + std::string(tok.substr(0, 32)) + "'");
            } else if (vt.empty()) {
                fail("bad vertex reference '" + std::string(tok.substr(0, 32)) + "'");
            }
        }
        if (v.empty()) fail("bad vertex reference '" + std::string(tok.substr(0, 32)) + "'");
        Corner corner{resolve(v, static_cast<int64_t>(positions_.size()), tok),
                      vn.empty() ? kNoIndex : resolve(vn, static_cast<int64_t>(normals_.size()), tok)};
        if (!vt.empty()) resolve(vt, texcoords_, tok); // syntax only: texture coordinates are unused
        if (n == 0) {
            first = corner;
        } else if (n >= 2) {
            out.push_back(first);
            out.push_back(prev);
            out.push_back(corner);
        }
        prev = corner;
        ++n;
    }
    if (n < 3) fail("face has " + std::to_string(n) + " vertices, needs at least 3");
}

Mesh Parser::run(std::string_view text) {
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++line_no_;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        Cursor c{line};
        const std::string_view key = c.token();
        if (key.empty() || key[0] == '#') continue;
        if (key == "v") {
            read_vector(c, positions_, "vertex");
        } else if (key == "vn") {
            read_vector(c, normals_, "normal");
        } else if (key == "vt") {
            ++texcoords_;
        } else if (key == "f") {
            read_face(c);
        }
        // Anything else (o, g, s, usemtl, mtllib, l, p, curves...) does not shape a skin.
    }
    return assemble();
}


Mesh Parser::assemble() {
    const glm::mat3 linear(transform_);
    const float det = glm::determinant(linear);
    if (!std::isfinite(det) || det == 0.0f)
        throw InputError(source_ + ": the transform is singular or not finite");
    const glm::mat3 normal_matrix = glm::inverseTranspose(linear);
    const bool mirrored = det < 0.0f;

    std::vector<glm::vec3> world(positions_.size());
    for (std::size_t i = 0; i < positions_.size(); ++i)
        world[i] = glm::vec3(transform_ * glm::vec4(positions_[i], 1.0f));
    // A file normal that is zero or non-finite is treated as absent.
    std::vector<glm::vec3> world_normals(normals_.size());
    std::vector<bool> normal_ok(normals_.size());
    for (std::size_t i = 0; i < normals_.size(); ++i) {
        const glm::vec3 n = normal_matrix * normals_[i];
        const float len = glm::length(n);
        normal_ok[i] = finite(n) && std::isfinite(len) && len > 0.0f;
        world_normals[i] = normal_ok[i] ? n / len : glm::vec3(0.0f);
    }

    Mesh mesh;
    mesh.source = source_;
    const int64_t np = static_cast<int64_t>(positions_.size());
    const int64_t nn = static_cast<int64_t>(normals_.size());
    // Mesh vertex per (position, normal) pair; the key packs both (normal np..: none).
    std::unordered_map<uint64_t, uint32_t> vertex_of;
    vertex_of.reserve(corners_.size() / 2);
    std::vector<bool> computed; // per mesh vertex: normal accumulated from faces
    const std::size_t triangles = corners_.size() / 3;
    mesh.triangles.reserve(triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        const Corner* c = &corners_[3 * t];
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
            ok = ok && c[k].position >= 0 && c[k].position < np &&
                 (c[k].normal == kNoIndex || (c[k].normal >= 0 && c[k].normal < nn));
        }
        if (ok) {
            const glm::vec3 &a = world[c[0].position], &b = world[c[1].position],
                            &d = world[c[2].position];
            const glm::vec3 area = glm::cross(b - a, d - a);
            ok = finite(a) && finite(b) && finite(d) && finite(area) && glm::dot(area, area) > 0.0f;
        }
        if (!ok) {
            ++mesh.dropped_triangles;
            continue;
        }
        glm::uvec3 tri;
        for (int k = 0; k < 3; ++k) {
            const bool has_normal = c[k].normal != kNoIndex && normal_ok[c[k].normal];
            const uint64_t key = static_cast<uint64_t>(c[k].position) * static_cast<uint64_t>(nn + 1) +
                                 static_cast<uint64_t>(has_normal ? c[k].normal : nn);
            auto [it, inserted] = vertex_of.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
            if (inserted) {
                mesh.positions.push_back(world[c[k].position]);
                mesh.normals.push_back(has_normal ? world_normals[c[k].normal] : glm::vec3(0.0f));
                computed.push_back(!has_normal);
            }
            tri[k] = it->second;
        }
        if (mirrored) std::swap(tri[1], tri[2]);
        mesh.triangles.push_back(tri);
    }

    // Area-weighted normals: the unnormalized cross product is twice the area times the normal.
    std::vector<glm::vec3> fallback(mesh.positions.size(), glm::vec3(0.0f));
    for (const glm::uvec3& tri : mesh.triangles) {
        const glm::vec3 n = glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                       mesh.positions[tri[2]] - mesh.positions[tri[0]]);
        for (int k = 0; k < 3; ++k) {
            if (!computed[tri[k]]) continue;
            mesh.normals[tri[k]] += n;
            fallback[tri[k]] = n;
        }
    }
    for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
        if (!computed[i]) continue;
        glm::vec3 n = mesh.normals[i];
        // Faces that cancel (a sheet folded onto itself) or overflow: use any one face's normal.
        if (!finite(n) || glm::dot(n, n) == 0.0f || !std::isfinite(glm::dot(n, n))) n = fallback[i];
        n /= std::max(std::max(std::abs(n.x), std::abs(n.y)), std::abs(n.z)); // avoid overflow
        mesh.normals[i] = glm::normalize(n);
    }
    return mesh;
}

} // namespace

Mesh parse_obj(std::string_view text, const std::string& source_name, const glm::mat4& transform) {
    Parser parser(source_name, transform);
    return parser.run(text);
}

Mesh load_obj(const std::filesystem::path& path, const glm::mat4& transform) {
    const std::string name = path.string();
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(name + ": cannot read: " + ec.message());
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(name + ": cannot open");
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size) throw InputError(name + ": short read");
    Mesh mesh = parse_obj(text, name, transform);
    if (mesh.triangles.empty() && mesh.dropped_triangles == 0)
        throw InputError(name + ": no faces (f lines): not a mesh");
    return mesh;
}

} // namespace fg::scene
