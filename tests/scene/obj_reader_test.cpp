// The OBJ reader: every face-vertex form, negative indices, fan triangulation, computed and
// transformed normals, what is dropped and what is an error, and the three real skins.
#include "core/error.h"
#include "scene/obj_reader.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <random>
#include <string>

namespace fg::test {
namespace {

using scene::Mesh;
using scene::parse_obj;

Mesh parse(const std::string& text, const glm::mat4& m = glm::mat4(1)) {
    return parse_obj(text, "t.obj", m);
}

// The message of the InputError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(ObjReader, AllFaceVertexFormsAndNegativeIndices) {
    const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";
    for (const char* face : {"f 1 2 3", "f 1/1 2/2 3/3", "f 1//1 2//1 3//1", "f 1/1/1 2/2/1 3/3/1",
                             "f -3 -2 -1", "f -3/-3/-1 -2/-2/-1 -1/-1/-1"}) {
        const Mesh m = parse(head + face + "\n");
        ASSERT_EQ(m.triangles.size(), 1u) << face;
        EXPECT_EQ(m.dropped_triangles, 0u) << face;
        EXPECT_EQ(m.positions.size(), 3u) << face;
        const glm::uvec3 t = m.triangles[0];
        EXPECT_EQ(m.positions[t[1]], glm::vec3(1, 0, 0)) << face;
        for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1)) << face;
    }
}

TEST(ObjReader, PolygonsAreFanned) {
    const Mesh m = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4 5\n");
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(m.positions[m.triangles[2][0]], glm::vec3(0, 0, 0));
    EXPECT_EQ(m.positions[m.triangles[2][2]], glm::vec3(-1, 0.5, 0));
}

TEST(ObjReader, ComputedNormalsAreAreaWeightedAndFollowTheWinding) {
    // Two triangles at a right angle sharing edge (0,0,0)-(1,0,0): one in z=0 (normal +z) with
    // area 2, one in y=0 (normal +y by its winding) with area 0.5. The shared vertices' normal
    // weights them 4:1.
    const Mesh m = parse("v 0 0 0\nv 1 0 0\nv 0 4 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\n");
    ASSERT_EQ(m.triangles.size(), 2u);
    const glm::vec3 expected = glm::normalize(glm::vec3(0, 0.5f, 2.0f));
    const glm::vec3 shared = m.normals[m.triangles[0][0]];
    EXPECT_NEAR(shared.x, expected.x, 1e-6f);
    EXPECT_NEAR(shared.y, expected.y, 1e-6f);
    EXPECT_NEAR(shared.z, expected.z, 1e-6f);
    EXPECT_EQ(m.normals[m.triangles[0][2]], glm::vec3(0, 0, 1));
}

TEST(ObjReader, SplitNormalsMakeSeparateVertices) {
    const Mesh m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 -1\n"
                         "f 1//1 2//1 3//1\nf 2//2 4//2 3//2\n");
    EXPECT_EQ(m.positions.size(), 6u);
}

TEST(ObjReader, TransformMovesPositionsAndNormalsByTheInverseTranspose) {
    // Non-uniform scale: the plane x + y = 1 keeps a normal along (1,1,0) only through the inverse
    // transpose. A mirror (negative determinant) must flip the winding to keep it outward.
    const std::string text = "v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
    const glm::mat4 scale = glm::scale(glm::mat4(1), glm::vec3(2, 1, 1));
    const Mesh m = parse(text, glm::translate(glm::mat4(1), glm::vec3(10, 0, 0)) * scale);
    EXPECT_EQ(m.positions[m.triangles[0][0]], glm::vec3(12, 0, 0));
    const glm::vec3 n = m.normals[0];
    const glm::vec3 expected = glm::normalize(glm::vec3(0.5f, 1, 1));
    EXPECT_NEAR(glm::dot(n, expected), 1.0f, 1e-6f);
    const Mesh mirrored = parse(text, glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1)));
    const glm::uvec3 t = mirrored.triangles[0];
    const glm::vec3 geometric = glm::cross(mirrored.positions[t[1]] - mirrored.positions[t[0]],
                                           mirrored.positions[t[2]] - mirrored.positions[t[0]]);
    EXPECT_GT(glm::dot(geometric, mirrored.normals[t[0]]), 0.0f);
    EXPECT_THROW(parse(text, glm::scale(glm::mat4(1), glm::vec3(0, 1, 1))), InputError);
}

TEST(ObjReader, BadTrianglesAreDroppedAndCounted) {
    const Mesh m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv nan 0 0\nv 1e50 0 0\n"
                         "f 1 2 3\n"     // kept
                         "f 1 2 4\n"     // collinear: zero area
                         "f 1 1 3\n"     // repeated vertex
                         "f 1 2 9\n"     // index past the end
                         "f 0 2 3\n"     // 0 is never valid
                         "f -9 2 3\n"    // before the first vertex
                         "f 1 2 5\n"     // NaN
                         "f 1 3 6\n"     // overflows float: infinite
                         "f 1//7 2//7 3//7\n" // normal index out of range
                         "f 1 2 99999999999999999999\n"); // does not fit 64 bits
    EXPECT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.dropped_triangles, 9u);
}

TEST(ObjReader, SyntaxErrorsNameFileLineAndProblem) {
    EXPECT_EQ(error_of("v 0 0 0\nv 1 x 0\n"), "t.obj:2: vertex: 'x' is not a number");
    EXPECT_EQ(error_of("v 0 0\n"), "t.obj:1: vertex needs 3 numbers, got 2");
    EXPECT_EQ(error_of("v 0 0 0\nf 1 1\n"), "t.obj:2: face has 2 vertices, needs at least 3");
    EXPECT_EQ(error_of("\n\nf 1/2/3/4 1 1\n"), "t.obj:3: bad vertex reference '1/2/3/4'");
    EXPECT_EQ(error_of("f a b c\n"), "t.obj:1: bad vertex reference 'a'");
    EXPECT_EQ(error_of("f 1/ 2 3\n"), "t.obj:1: bad vertex reference '1/'");
    EXPECT_EQ(error_of("vn 0 0 1 junk\n"), "t.obj:1: normal: 'junk' is not a number");
    // Comments, blank lines, CRLF and unknown statements are fine.
    EXPECT_EQ(error_of("# c\r\n\r\no x\r\ng y\r\nusemtl m\r\ns 1\r\nv 0 0 0\r\n"), "");
}

TEST(ObjReader, ArbitraryBytesNeverCrash) {
    // Random mutations of a valid file: each either parses or throws InputError, nothing else.
    const std::string base = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\nf -1 -2 -3\n";
    std::mt19937 rng(7);
    const char alphabet[] = "0123456789-+./ \n\tfvnte#\0\xff";
    for (int i = 0; i < 3000; ++i) {
        std::string s = base;
        const int edits = 1 + static_cast<int>(rng() % 8);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = rng() % s.size();
            const char c = alphabet[rng() % (sizeof(alphabet) - 1)];
            if (rng() % 2) s[at] = c; else s.insert(s.begin() + static_cast<long>(at), c);
        }
        try {
            const Mesh m = parse(s);
            for (const glm::uvec3& t : m.triangles)
                for (int k = 0; k < 3; ++k) ASSERT_LT(t[k], m.positions.size());
            ASSERT_EQ(m.normals.size(), m.positions.size());
        } catch (const InputError&) {
        }
    }
}

TEST(ObjReader, LoadOfAMissingOrEmptyFileIsAnInputError) {
    EXPECT_THROW(scene::load_obj("/nonexistent/x.obj"), InputError);
    EXPECT_THROW(scene::load_obj("/dev/null"), InputError);
}

struct RealMesh {
    const char* file;
    std::size_t positions, triangles; // whole file (the README counts the bear's body without eyes)
};

class RealSkins : public ::testing::TestWithParam<RealMesh> {};

TEST_P(RealSkins, CountsMatchAndWindingAgreesWithNormals) {
    const RealMesh r = GetParam();
    const Mesh m = scene::load_obj(std::string(FURGATHER_SHARED_DATA) + "/" + r.file);
    EXPECT_EQ(m.dropped_triangles, 0u);
    EXPECT_EQ(m.triangles.size(), r.triangles);
    EXPECT_EQ(m.positions.size(), r.positions);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    // README: cross(v1 - v0, v2 - v0) points along the vertex normals in all three meshes.
    std::size_t disagree = 0;
    for (const glm::uvec3& t : m.triangles) {
        const glm::vec3 g = glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
        const glm::vec3 n = m.normals[t[0]] + m.normals[t[1]] + m.normals[t[2]];
        disagree += glm::dot(g, n) <= 0.0f;
    }
    // A few creased triangles may face away from their averaged vertex normals; 1% allows them,
    // a flipped winding would fail nearly all.
    EXPECT_LT(disagree, m.triangles.size() / 100) << disagree << " triangles face against their normals";
}

// Bear: body 21,481 / 40,060 plus two eyes (482 vertices, 912 triangles). Ratboy: 12,909 /
// 25,814. Sintel: 3,046 positions, each always paired with the same vn, so no vertex is
// split by its normals.
INSTANTIATE_TEST_SUITE_P(Data, RealSkins,
                         ::testing::Values(RealMesh{"bear/bear.obj", 21963, 40972},
                                           RealMesh{"ratboy/ratboy_body.obj", 12909, 25814},
                                           RealMesh{"sintel/sintel.obj", 3046, 5952}),
                         [](const auto& param_info) {
                             const std::string f = param_info.param.file;
                             return f.substr(0, f.find('/'));
                         });

} // namespace
} // namespace fg::test
