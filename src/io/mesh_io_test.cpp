// SPDX-License-Identifier: MIT
// OBJ/OFF reading and writing: accepted syntax, one test per kind of bad input (each error
// must name the file and line), write -> read round trips, seeded truncation and corruption
// fuzzing, and the real meshes fetched by scripts/fetch_assets.sh (skipped when missing).
#include "io/mesh_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace sgl {
namespace {

std::vector<uint32_t> corners(const Mesh& m, int f) {
    return std::vector<uint32_t>(m.face(f).begin(), m.face(f).end());
}

/// The error of `r`, which must be one, as "file:line:col: message".
template <typename T>
std::string errorOf(const Result<T>& r) {
    EXPECT_FALSE(r.ok());
    return r.ok() ? std::string() : r.error().toString();
}

// ---- OBJ -----------------------------------------------------------------------------------

TEST(ObjRead, VerticesFacesAndIgnoredStatements) {
    const char* text =
        "# a comment\n"
        "mtllib cube.mtl\n"
        "o thing\n"
        "v 0 0 0\n"
        "v\t1.0  0 0   # trailing comment\n"
        "v +1 1. 0\r\n"
        "v -0 1e0 0 1.0\n"  // optional w
        "vt 0 0\n"
        "vn 0 0 1\n"
        "g group\n"
        "s 1\n"
        "usemtl red\n"
        "f 1 2 3\n"
        "f 1/1 3/2/1 4//1\n"
        "f -4 -2 -1\n"  // relative: vertices 1, 3, 4
        "f 1 2 3 4\n"
        "\n"
        "   \n";
    Result<Mesh> r = parseObj(text, "t.obj");
    ASSERT_TRUE(r.ok()) << r.error().toString();
    const Mesh& m = *r;
    ASSERT_EQ(m.vertexCount(), 4);
    EXPECT_EQ(m.positions[1], vec3(1, 0, 0));
    EXPECT_EQ(m.positions[2], vec3(1, 1, 0));
    EXPECT_EQ(m.positions[3], vec3(0, 1, 0));
    ASSERT_EQ(m.faceCount(), 4);
    EXPECT_EQ(corners(m, 0), (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(corners(m, 1), (std::vector<uint32_t>{0, 2, 3}));
    EXPECT_EQ(corners(m, 2), (std::vector<uint32_t>{0, 2, 3}));
    EXPECT_EQ(corners(m, 3), (std::vector<uint32_t>{0, 1, 2, 3}));
    EXPECT_FALSE(m.hasColors());
    EXPECT_FALSE(m.hasNormals());
    EXPECT_TRUE(m.validate().ok());
}

TEST(ObjRead, VertexColoursAndForwardReferences) {
    Result<Mesh> r = parseObj("f 1 2 3\nv 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0.5 1\n", "c.obj");
    ASSERT_TRUE(r.ok()) << r.error().toString();
    ASSERT_EQ(r->colors.size(), 3u);
    EXPECT_EQ(r->colors[0], vec4(1, 0, 0, 1));
    EXPECT_EQ(r->colors[1], vec4(1, 1, 1, 1));  // no colour given: white
    EXPECT_EQ(r->colors[2], vec4(0, 0.5f, 1, 1));
}

TEST(ObjRead, EmptyAndCommentOnlyInputGiveEmptyMeshes) {
    for (const char* text : {"", "\n\n", "# nothing\n   # more\n", "o a\ng b\n"}) {
        Result<Mesh> r = parseObj(text, "e.obj");
        ASSERT_TRUE(r.ok()) << r.error().toString();
        EXPECT_TRUE(r->empty());
    }
    // Isolated vertices are fine.
    Result<Mesh> r = parseObj("v 1 2 3\nv 4 5 6\n", "iso.obj");
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->vertexCount(), 2);
    EXPECT_EQ(r->faceCount(), 0);
}

struct BadInput {
    const char* text;
    const char* where;    ///< expected "file:line[:col]" prefix
    const char* message;  ///< expected to appear in the message
};

TEST(ObjRead, BadInputsNameFileLineAndColumn) {
    const BadInput cases[] = {
        {"v 0 0 0\nv 1 x 0\n", "bad.obj:2:5", "expected a number, found 'x'"},
        {"v 0 0\n", "bad.obj:1:1", "3 coordinates"},
        {"v 0 0 0 1 1\n", "bad.obj:1:1", "found 5"},
        {"v 0 0 nan\n", "bad.obj:1:7", "expected a number"},
        {"v 0 0 1e99\n", "bad.obj:1:7", "expected a number"},
        {"v 0 0 3.1+e2\n", "bad.obj:1:7", "expected a number"},
        {"v 0 0 0\nv 1 0 0\nf 1 2\n", "bad.obj:3:1", "at least 3 vertices"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n", "bad.obj:5:7", "index 9 is out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "bad.obj:4:3", "index 0 is invalid"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 -4 2\n", "bad.obj:4:5", "relative vertex index -4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 a/2 2\n", "bad.obj:4:5", "expected a vertex index"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 /2 2\n", "bad.obj:4:5", "expected a vertex index"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999\n", "bad.obj:4:7", "out of range"},
        {"v 0 0 0\n  vertex 1 2 3\n", "bad.obj:2:3", "unknown OBJ statement 'vertex'"},
        {"\x01\x02\x03\n", "bad.obj:1:1", "unknown OBJ statement"},
    };
    for (const BadInput& c : cases) {
        std::string e = errorOf(parseObj(c.text, "bad.obj"));
        EXPECT_EQ(e.rfind(c.where, 0), 0u) << "got: " << e << "\nfor: " << c.text;
        EXPECT_NE(e.find(c.message), std::string::npos) << "got: " << e << "\nfor: " << c.text;
    }
}

// ---- OFF -----------------------------------------------------------------------------------

TEST(OffRead, HeaderCountsVerticesFacesAndComments) {
    const char* text =
        "# leading comment\n"
        "OFF\n"
        "\n"
        "4 2 5   # nv nf ne\n"
        "0 0 0\n"
        "1 0 0 # comment\n"
        "\t1 1 0\n"
        "0 1 0\n"
        "# between\n"
        "3 0 1 2\n"
        "3   0 2 3 1 0 0\n"  // face colour ignored
        "# trailing comment\n\n";
    Result<Mesh> r = parseOff(text, "t.off");
    ASSERT_TRUE(r.ok()) << r.error().toString();
    EXPECT_EQ(r->vertexCount(), 4);
    EXPECT_EQ(r->positions[2], vec3(1, 1, 0));
    ASSERT_EQ(r->faceCount(), 2);
    EXPECT_EQ(corners(*r, 1), (std::vector<uint32_t>{0, 2, 3}));
    EXPECT_TRUE(r->validate().ok());
}

TEST(OffRead, CountsOnTheHeaderLineAndPolygons) {
    Result<Mesh> r =
        parseOff("OFF 5 1 0\n0 0 0\n1 0 0\n1 1 0\n0.5 2 0\n0 1 0\n5 0 1 2 3 4\n", "p.off");
    ASSERT_TRUE(r.ok()) << r.error().toString();
    EXPECT_EQ(r->faceSize(0), 5);
}

TEST(OffRead, ColourAndNormalVariants) {
    // COFF with float RGBA, integer RGB (0..255) and a colormap index (ignored: white).
    Result<Mesh> c =
        parseOff("COFF\n3 1 0\n0 0 0 1 0 0 0.5\n1 0 0 0 255 0\n0 1 0 7\n3 0 1 2\n", "c.off");
    ASSERT_TRUE(c.ok()) << c.error().toString();
    ASSERT_EQ(c->colors.size(), 3u);
    EXPECT_EQ(c->colors[0], vec4(1, 0, 0, 0.5f));
    EXPECT_EQ(c->colors[1], vec4(0, 1, 0, 1));
    EXPECT_EQ(c->colors[2], vec4(1, 1, 1, 1));
    Result<Mesh> n =
        parseOff("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "n.off");
    ASSERT_TRUE(n.ok()) << n.error().toString();
    ASSERT_EQ(n->normals.size(), 3u);
    EXPECT_EQ(n->normals[2], vec3(0, 0, 1));
    Result<Mesh> st =
        parseOff("STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n", "st.off");
    ASSERT_TRUE(st.ok()) << st.error().toString();
    EXPECT_EQ(st->positions[1], vec3(1, 0, 0));
    // Extra numbers on a plain OFF vertex line are ignored.
    Result<Mesh> extra = parseOff("OFF\n3 1 0\n0 0 0 9\n1 0 0 9\n0 1 0 9\n3 0 1 2\n", "x.off");
    ASSERT_TRUE(extra.ok()) << extra.error().toString();
}

TEST(OffRead, EmptyMeshAndIsolatedVertices) {
    Result<Mesh> e = parseOff("OFF\n0 0 0\n", "e.off");
    ASSERT_TRUE(e.ok()) << e.error().toString();
    EXPECT_TRUE(e->empty());
    Result<Mesh> iso = parseOff("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n9 9 9\n3 0 1 2\n", "i.off");
    ASSERT_TRUE(iso.ok()) << iso.error().toString();
    HalfedgeMesh he = HalfedgeMesh::fromMesh(*iso);
    EXPECT_EQ(he.numVertices(), 4);
    EXPECT_TRUE(he.isIsolated(3));
}

TEST(OffRead, BadInputsNameFileAndLine) {
    const BadInput cases[] = {
        {"", "bad.off:1", "missing OFF header"},
        {"# only a comment\n", "bad.off:1", "missing OFF header"},
        {"3 1 0\n0 0 0\n", "bad.off:1:1", "missing OFF header"},
        {"PLY\n", "bad.off:1:1", "missing OFF header"},
        {"4OFF\n", "bad.off:1:1", "unsupported OFF variant"},
        {"nOFF\n", "bad.off:1:1", "unsupported OFF variant"},
        {"OFF BINARY\n", "bad.off:1:5", "binary OFF"},
        {"OFF\n", "bad.off:2", "expected the counts"},
        {"OFF\n3\n", "bad.off:2:1", "expected the counts"},
        {"OFF\n3 x 0\n", "bad.off:2:3", "non-negative count"},
        {"OFF\n-3 1 0\n", "bad.off:2:1", "non-negative count"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n", "bad.off:5", "announced 3 vertices, found 2"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n", "bad.off:6", "announced 1 faces, found 0"},
        {"OFF\n3 1 0\n0 0 0\n1 0 q\n0 1 0\n3 0 1 2\n", "bad.off:4:5", "expected a number"},
        {"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "bad.off:4", "needs 3 numbers"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "bad.off:6:7", "index 3 is out of range"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "bad.off:6:5", "out of range"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "bad.off:6:1", "at least 3 needed"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "bad.off:6", "announces 4 vertices"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n", "bad.off:6:5", "vertex index"},
        {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "bad.off:7:1", "unexpected data"},
        {"COFF\n1 0 0\n0 0 0 1 0\n", "bad.off:3:7", "3 or 4 colour components"},
        {"OFF\n99999999999 1 0\n", "bad.off:2:1", "non-negative count"},
    };
    for (const BadInput& c : cases) {
        std::string e = errorOf(parseOff(c.text, "bad.off"));
        EXPECT_EQ(e.rfind(c.where, 0), 0u) << "got: " << e << "\nfor: " << c.text;
        EXPECT_NE(e.find(c.message), std::string::npos) << "got: " << e << "\nfor: " << c.text;
    }
}

TEST(OffRead, HugeCountsDoNotAllocate) {
    // A corrupt header must fail on the missing data, not on memory.
    std::string e = errorOf(parseOff("OFF\n1000000000 1000000000 0\n0 0 0\n", "big.off"));
    EXPECT_NE(e.find("announced 1000000000 vertices, found 1"), std::string::npos) << e;
}

// ---- Round trips -----------------------------------------------------------------------------

/// A seeded random mesh: awkward floats (negative, tiny, large, -0) and faces of 3..6 corners.
Mesh randomMesh(std::mt19937& rng, int vertices, int faces) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::uniform_int_distribution<int> e(-30, 30);
    Mesh m;
    for (int v = 0; v < vertices; ++v)
        m.positions.push_back(vec3(std::ldexp(u(rng), e(rng)), u(rng) * 1000.0f, -0.0f + u(rng)));
    m.positions[0].x = -0.0f;
    std::uniform_int_distribution<uint32_t> pick(0, uint32_t(vertices - 1));
    std::uniform_int_distribution<int> size(3, 6);
    for (int f = 0; f < faces; ++f) {
        std::vector<uint32_t> c;
        for (int k = size(rng); k > 0; --k) c.push_back(pick(rng));
        m.addFace(c);
    }
    return m;
}

void expectSameGeometry(const Mesh& a, const Mesh& b) {
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (size_t v = 0; v < a.positions.size(); ++v)
        for (int c = 0; c < 3; ++c)  // bit for bit, the sign of zero included
            EXPECT_EQ(std::signbit(a.positions[v][c]), std::signbit(b.positions[v][c]));
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.faceIndices, b.faceIndices);
    EXPECT_EQ(a.faceStarts, b.faceStarts);
}

TEST(MeshRoundTrip, ObjWriteThenReadIsIdentical) {
    std::mt19937 rng(42);
    for (int trial = 0; trial < 10; ++trial) {
        Mesh m = randomMesh(rng, 50, 80);
        Result<Mesh> back = parseObj(formatObj(m), "rt.obj");
        ASSERT_TRUE(back.ok()) << back.error().toString();
        expectSameGeometry(m, *back);
        EXPECT_FALSE(back->hasColors());
    }
}

TEST(MeshRoundTrip, OffWriteThenReadIsIdentical) {
    std::mt19937 rng(43);
    for (int trial = 0; trial < 10; ++trial) {
        Mesh m = randomMesh(rng, 40, 60);
        Result<Mesh> back = parseOff(formatOff(m), "rt.off");
        ASSERT_TRUE(back.ok()) << back.error().toString();
        expectSameGeometry(m, *back);
    }
}

TEST(MeshRoundTrip, ColoursAndNormals) {
    std::mt19937 rng(44);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Mesh m = randomMesh(rng, 20, 10);
    for (int v = 0; v < 20; ++v) {
        m.colors.push_back(vec4(u(rng), u(rng), u(rng), u(rng)));
        m.normals.push_back(normalize(vec3(u(rng), u(rng), 1.0f)));
    }
    Result<Mesh> off = parseOff(formatOff(m), "rt.off");  // CNOFF
    ASSERT_TRUE(off.ok()) << off.error().toString();
    expectSameGeometry(m, *off);
    EXPECT_EQ(off->colors, m.colors);
    EXPECT_EQ(off->normals, m.normals);
    Result<Mesh> obj = parseObj(formatObj(m), "rt.obj");  // RGB only
    ASSERT_TRUE(obj.ok()) << obj.error().toString();
    ASSERT_EQ(obj->colors.size(), m.colors.size());
    for (size_t v = 0; v < m.colors.size(); ++v)
        EXPECT_EQ(obj->colors[v], vec4(m.colors[v].xyz(), 1.0f));
}

TEST(MeshRoundTrip, EmptyMesh) {
    Mesh empty;
    Result<Mesh> obj = parseObj(formatObj(empty), "e.obj");
    ASSERT_TRUE(obj.ok());
    EXPECT_TRUE(obj->empty());
    Result<Mesh> off = parseOff(formatOff(empty), "e.off");
    ASSERT_TRUE(off.ok()) << off.error().toString();
    EXPECT_TRUE(off->empty());
}

TEST(MeshFiles, WriteReadByExtensionAndFileErrors) {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("softgl_mesh_io_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::mt19937 rng(45);
    Mesh m = randomMesh(rng, 10, 5);
    for (const char* name : {"a.obj", "b.OFF"}) {
        ASSERT_TRUE(writeMesh(m, dir / name).ok()) << name;
        Result<Mesh> back = readMesh(dir / name);
        ASSERT_TRUE(back.ok()) << back.error().toString();
        expectSameGeometry(m, *back);
    }
    EXPECT_NE(errorOf(readMesh(dir / "c.ply")).find("unknown mesh format"), std::string::npos);
    EXPECT_FALSE(writeMesh(m, dir / "c.stl").ok());
    std::string missing = errorOf(readOff(dir / "missing.off"));
    EXPECT_NE(missing.find("missing.off"), std::string::npos) << missing;
    EXPECT_NE(missing.find("cannot open"), std::string::npos) << missing;
    // Errors from a file carry its path.
    {
        std::FILE* f = std::fopen((dir / "bad.off").c_str(), "w");
        ASSERT_NE(f, nullptr);
        std::fputs("OFF\n1 0 0\n0 zero 0\n", f);
        std::fclose(f);
    }
    std::string bad = errorOf(readMesh(dir / "bad.off"));
    EXPECT_EQ(bad.rfind((dir / "bad.off").string() + ":3:3:", 0), 0u) << bad;
    std::filesystem::remove_all(dir);
}

// ---- Fuzzing -------------------------------------------------------------------------------

/// Parsing any prefix or corruption of a valid file returns (never crashes), and a successful
/// parse always gives a mesh that validates.
template <typename Parse>
void fuzz(const std::string& valid, Parse parse, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<size_t> cut(0, valid.size());
    const char junk[] = " \n\t#-+.0123456789eEfv/x\r\x7f";
    for (int trial = 0; trial < 400; ++trial) {
        std::string text = valid.substr(0, cut(rng));
        if (trial % 2 == 1 && !text.empty()) {
            // Also overwrite a few bytes.
            std::uniform_int_distribution<size_t> pos(0, text.size() - 1);
            for (int k = 0; k < 3; ++k) text[pos(rng)] = junk[rng() % (sizeof junk - 1)];
        }
        Result<Mesh> r = parse(text);
        if (r.ok()) {
            EXPECT_TRUE(r->validate().ok()) << r->validate().error().toString();
        } else {
            EXPECT_EQ(r.error().toString().rfind("fuzz", 0), 0u) << r.error().toString();
        }
    }
}

TEST(MeshFuzz, TruncatedAndCorruptedObjNeverCrashes) {
    std::mt19937 rng(46);
    std::string valid = formatObj(randomMesh(rng, 30, 40));
    fuzz(
        valid, [](const std::string& t) { return parseObj(t, "fuzz.obj"); }, 1);
}

TEST(MeshFuzz, TruncatedAndCorruptedOffNeverCrashes) {
    std::mt19937 rng(47);
    Mesh m = randomMesh(rng, 30, 40);
    m.colors.assign(30, vec4(0.5f));
    std::string valid = "# comment\n" + formatOff(m);
    fuzz(
        valid, [](const std::string& t) { return parseOff(t, "fuzz.off"); }, 2);
    // A strict truncation of the face list is always an error (the counts don't match).
    std::string off = formatOff(randomMesh(rng, 10, 10));
    size_t lastFace = off.rfind('\n', off.size() - 2);
    EXPECT_FALSE(parseOff(off.substr(0, lastFace + 1), "fuzz.off").ok());
}

// ---- Real meshes (scripts/fetch_assets.sh) ---------------------------------------------------

std::filesystem::path assetPath(const char* name) {
    const char* env = std::getenv("SOFTGL_SOURCE_DIR");
    std::filesystem::path root = env ? env : SOFTGL_SOURCE_DIR;
    return root / "assets" / "meshes" / name;
}

#define SKIP_WITHOUT_ASSET(path)        \
    if (!std::filesystem::exists(path)) \
    GTEST_SKIP() << "mesh asset " << (path) << " is missing; run scripts/fetch_assets.sh"

TEST(MeshAssets, ClosedBunnyIsGenusZero) {
    std::filesystem::path path = assetPath("bunny00.off");
    SKIP_WITHOUT_ASSET(path);
    Result<Mesh> mesh = readMesh(path);
    ASSERT_TRUE(mesh.ok()) << mesh.error().toString();
    EXPECT_EQ(mesh->vertexCount(), 37706);
    EXPECT_EQ(mesh->faceCount(), 75408);
    EXPECT_TRUE(mesh->isTriangleMesh());
    HalfedgeMesh he = HalfedgeMesh::fromMesh(*mesh);
    EXPECT_TRUE(he.warnings().empty()) << he.warnings().front().message;
    EXPECT_EQ(he.numEdges(), 75408 * 3 / 2);
    EXPECT_EQ(he.eulerCharacteristic(), 2);
    EXPECT_TRUE(he.boundaryEdges().empty());
    for (int v = 0; v < he.numVertices(); v += 97) {
        EXPECT_FALSE(he.isBoundaryVertex(v));
        EXPECT_NEAR(length(he.vertex(v).normal), 1.0f, 1e-5f);
    }
}

TEST(MeshAssets, OtherOffMeshes) {
    struct Case {
        const char* name;
        int vertices, faces;
        bool closed;
        int euler;  ///< V - E + F: 2 - 2 genus for a closed surface, 1 for a disc
    };
    for (const Case& c : {Case{"elephant.off", 2775, 5558, true, -4},
                          Case{"mesh_with_border.off", 548, 1014, false, 1},
                          Case{"cube_quad.off", 8, 6, true, 2}}) {
        std::filesystem::path path = assetPath(c.name);
        SKIP_WITHOUT_ASSET(path);
        Result<Mesh> mesh = readMesh(path);
        ASSERT_TRUE(mesh.ok()) << mesh.error().toString();
        EXPECT_EQ(mesh->vertexCount(), c.vertices) << c.name;
        EXPECT_EQ(mesh->faceCount(), c.faces) << c.name;
        HalfedgeMesh he = HalfedgeMesh::fromMesh(*mesh);
        EXPECT_TRUE(he.warnings().empty()) << c.name;
        EXPECT_EQ(he.boundaryEdges().empty(), c.closed) << c.name;
        EXPECT_EQ(he.boundaryLoops().empty(), c.closed) << c.name;
        EXPECT_EQ(he.eulerCharacteristic(), c.euler) << c.name;
    }
}

TEST(MeshAssets, ColouredOffWithCommentsBeforeTheHeader) {
    std::filesystem::path path = assetPath("mesh_with_colors.off");
    SKIP_WITHOUT_ASSET(path);
    Result<Mesh> mesh = readMesh(path);
    ASSERT_TRUE(mesh.ok()) << mesh.error().toString();
    EXPECT_EQ(mesh->vertexCount(), 8);
    EXPECT_EQ(mesh->faceCount(), 4);
    EXPECT_EQ(mesh->faceSize(3), 5);
    ASSERT_TRUE(mesh->hasColors());
    EXPECT_EQ(mesh->colors[0], vec4(0.9f, 0.0f, 0.0f, 1.0f));
}

TEST(MeshAssets, ObjModels) {
    std::filesystem::path box = assetPath("box.obj");
    SKIP_WITHOUT_ASSET(box);
    Result<Mesh> m = readMesh(box);
    ASSERT_TRUE(m.ok()) << m.error().toString();
    EXPECT_EQ(m->vertexCount(), 8);
    EXPECT_EQ(m->faceCount(), 6);
    HalfedgeMesh he = HalfedgeMesh::fromMesh(*m);
    EXPECT_TRUE(he.warnings().empty());
    EXPECT_EQ(he.eulerCharacteristic(), 2);

    std::filesystem::path spider = assetPath("spider.obj");
    SKIP_WITHOUT_ASSET(spider);
    Result<Mesh> s = readMesh(spider);
    ASSERT_TRUE(s.ok()) << s.error().toString();
    EXPECT_EQ(s->vertexCount(), 762);
    EXPECT_EQ(s->faceCount(), 1368);
    EXPECT_TRUE(s->validate().ok());
    // The spider has 6 faces whose edges clash with earlier faces: dropped, with warnings.
    HalfedgeMesh hs = HalfedgeMesh::fromMesh(*s);
    ASSERT_EQ(hs.warnings().size(), 6u);
    EXPECT_EQ(hs.numFaces(), 1368 - 6);
    EXPECT_EQ(hs.warnings()[0].inputFace, 1063);
    EXPECT_NE(hs.warnings()[0].message.find("585->574"), std::string::npos);
}

}  // namespace
}  // namespace sgl
